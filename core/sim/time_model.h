// How long an action takes to execute, in seconds. Episodes ask only this interface, so the
// kinematic model of the UR5 can replace the simple one without touching anything else.
#pragma once

#include <string_view>

#include "common/result.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"

namespace busboy {

class TimeModel {
 public:
  TimeModel() = default;
  TimeModel(const TimeModel&) = delete;
  TimeModel& operator=(const TimeModel&) = delete;
  TimeModel(TimeModel&&) = delete;
  TimeModel& operator=(TimeModel&&) = delete;
  virtual ~TimeModel() = default;

  virtual std::string_view name() const = 0;
  // Seconds to execute `action` from `before`, including sensing and planning for the decision;
  // refused with the reason when the cell cannot execute it.
  virtual Result<double> seconds(const Action& action, const TableState& before) const = 0;
  // No action of `kind` takes fewer seconds, in any state (0 is always a bound).
  virtual double leastSeconds(ActionKind /*kind*/) const { return 0.0; }
};

// Fixed durations per motion, plus travel on the table at a constant speed. The defaults are
// set from the paper's Table I: a single-object trip to the bin takes about 10 s (Random,
// Tier 1: 121.3 s for 12 items), a stack-grasp about 19 s (Stack, Tier 0 cups: 58.5 s for three).
class SimpleTimeModel final : public TimeModel {
 public:
  struct Parameters {
    double sense_and_plan_s = 1.5;     // capture, perceive and decide, once per action
    double grasp_s = 2.5;              // approach above, descend, close, lift
    double multi_grasp_extra_s = 0.5;  // aligning the jaws between two units
    double bin_round_trip_s = 6.0;     // to the bin, release, back above the table
    double pull_s = 2.0;               // descend into the dish or around the utensil, lift after
    double pull_speed = 0.10;          // m/s while dragging
    double stack_s = 8.0;              // grasp, lift, carry, place, release
    double table_travel_speed = 0.5;   // m/s between places on the table
  };

  SimpleTimeModel() = default;
  explicit SimpleTimeModel(const Parameters& parameters) : p_(parameters) {}

  std::string_view name() const override { return "simple"; }
  Result<double> seconds(const Action& action, const TableState& before) const override;
  // The fixed durations of the kind, with no travel or drag.
  double leastSeconds(ActionKind kind) const override;
  const Parameters& parameters() const { return p_; }

 private:
  double graspSeconds(const Grasp& grasp) const;
  Parameters p_;
};

}  // namespace busboy
