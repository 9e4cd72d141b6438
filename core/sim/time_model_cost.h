// The consolidate planner's cost from the project's models: the time model's seconds and the
// outcome model's failure probabilities (planning/action_cost.h is the interface; planning
// does not see the simulator).
//
//   expected_seconds = seconds + sum over the units the action means to bin of p_u * r_u
//
//  - p_u, the probability that unit u does not reach the bin on this trip: its grasp fails
//    (lip spread, plus utensil_slip for a utensil grasped alone), or for a multi-object grasp
//    it is the one of the two that slips out (half of multi_grasp_slip each); for the unit a
//    stack-grasp moves, also the pick slipping or the placement missing (a normal miss of
//    stack_placement_sigma per axis beyond the funnelling tolerance: exp(-tol^2 / 2 sigma^2)).
//  - r_u, the recovery: the seconds of one more trip that grasps u alone where it stood (at
//    the first of four rim points the arm reaches).
// A drop is charged the same recovery although the items are lost, so losing items never
// looks cheaper than carrying them, plus drop_penalty_s per unit dropped (drop_share of the
// failures): what a lost item is worth in seconds, 0 by default (time alone). A pull's end noise (4
// mm) is far inside the gripper's opening and is not charged. With NoiseModel::off()
// expected_seconds equals seconds.
#pragma once

#include <mutex>
#include <string>
#include <unordered_map>

#include "planning/action_cost.h"
#include "planning/planning_model.h"
#include "sim/noise_model.h"
#include "sim/outcome_simulator.h"
#include "sim/time_model.h"

namespace busboy {

class TimeModelCost final : public ActionCost {
 public:
  // `time` and `model` must outlive this object. Thread-safe.
  TimeModelCost(const TimeModel& time, const PlanningModel& model, const NoiseModel& noise,
                double drop_penalty_s = 0.0);

  std::string_view name() const override { return time_.name(); }
  // Throws std::runtime_error when the time model cannot time the action (out of reach).
  Result<ActionEstimate> estimate(const Action& action, const TableState& before) const override;
  // The time model's: the expected seconds add only recoveries to its seconds.
  double leastSeconds(ActionKind kind) const override { return time_.leastSeconds(kind); }
  // The time model's seconds, which the failures' recoveries only add to (and the kind's least
  // where the time model cannot time it: estimate refuses it then).
  double leastSecondsOf(const Action& action, const TableState& before) const override;
  // Times the action once for both.
  std::optional<ActionEstimate> estimateUnless(
      const Action& action, const TableState& before,
      const std::function<bool(double least)>& too_dear) const override;

 private:
  // The estimate of an action the time model times at `nominal` seconds.
  ActionEstimate estimateFrom(double nominal, const Action& action, const TableState& before) const;
  // Seconds of a single grasp of the unit from `level` up of stack `stack` of `state`.
  double recoverySeconds(const TableState& state, ItemLocation unit) const;

  const TimeModel& time_;
  const PlanningModel& model_;
  OutcomeSimulator outcomes_;
  double drop_penalty_s_;
  mutable std::mutex cache_mutex_;
  mutable std::unordered_map<std::string, double> recovery_cache_;
};

}  // namespace busboy
