// What an action costs the planner: the abstract interface the consolidate planner minimises.
// Planning must not depend on the simulator, so the time models live behind this interface and
// sim/time_model_cost.h adapts them (with the outcome model's failure probabilities).
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include "common/result.h"
#include "model/table_state.h"
#include "planning/action.h"

namespace busboy {

// Action's alternatives, in their order, for ActionCost::leastSeconds.
enum class ActionKind { Grasp, Pull, Stack, PullGrasp, StackGrasp };
static_assert(std::is_same_v<std::variant_alternative_t<4, Action>, StackGrasp> &&
              std::variant_size_v<Action> == 5);
inline ActionKind kindOf(const Action& action) { return static_cast<ActionKind>(action.index()); }
// Whether an action of `kind` ends in a grasp and a trip to the bin (finalGrasp, by kind).
inline bool endsInGrasp(ActionKind kind) {
  return kind == ActionKind::Grasp || kind == ActionKind::PullGrasp ||
         kind == ActionKind::StackGrasp;
}

struct ActionEstimate {
  double seconds = 0.0;              // nominal execution time, sensing and planning included, s
  double failure_probability = 0.0;  // that some item meant for the bin does not get there
  // seconds plus the expected time of recovering from the failures (see the implementation),
  // the quantity the planner minimises, s.
  double expected_seconds = 0.0;
};

class ActionCost {
 public:
  ActionCost() = default;
  ActionCost(const ActionCost&) = delete;
  ActionCost& operator=(const ActionCost&) = delete;
  ActionCost(ActionCost&&) = delete;
  ActionCost& operator=(ActionCost&&) = delete;
  virtual ~ActionCost() = default;

  virtual std::string_view name() const = 0;
  // The cost of executing `action` from `before`, the state it was planned in; refused with the
  // reason when the cell cannot execute it (the planner then leaves it out).
  virtual Result<ActionEstimate> estimate(const Action& action, const TableState& before) const = 0;
  // A lower bound on the expected seconds of every action of `kind` in every state, what the
  // planner prunes with before it plans and costs an action (the candidate builder checks every
  // estimate against it and throws std::logic_error below it). 0 is always one.
  virtual double leastSeconds(ActionKind /*kind*/) const { return 0.0; }
  // A lower bound on estimate(action, before)'s expected seconds, cheaper than the estimate:
  // what the planner prunes with once it has planned an action, before it costs it.
  virtual double leastSecondsOf(const Action& action, const TableState& /*before*/) const {
    return leastSeconds(kindOf(action));
  }
  // estimate(action, before), unless `too_dear` says true of leastSecondsOf(action, before):
  // nullopt then, and when the cell cannot execute it. What the planner calls once it has
  // planned an action, as a cost can then share the work of the two (the time model's seconds
  // are both the bound and the estimate's start).
  virtual std::optional<ActionEstimate> estimateUnless(
      const Action& action, const TableState& before,
      const std::function<bool(double least)>& too_dear) const;
};

// The stand-in when no time model is at hand (a policy made without one): one "second" per
// trip to the bin plus part_weight per pull or stack before the grasp, so the planner
// minimises trips first. Never fails.
class TripCountCost final : public ActionCost {
 public:
  static constexpr double kPartWeight = 0.01;
  std::string_view name() const override { return "trip-count"; }
  Result<ActionEstimate> estimate(const Action& action, const TableState& before) const override;
  double leastSeconds(ActionKind kind) const override;
};

}  // namespace busboy
