#include "planning/action_cost.h"

namespace busboy {

std::optional<ActionEstimate> ActionCost::estimateUnless(
    const Action& action, const TableState& before,
    const std::function<bool(double least)>& too_dear) const {
  if (too_dear(leastSecondsOf(action, before))) return std::nullopt;
  Result<ActionEstimate> e = estimate(action, before);
  if (!e) return std::nullopt;
  return *e;
}

Result<ActionEstimate> TripCountCost::estimate(const Action& action,
                                               const TableState& /*before*/) const {
  const double cost = leastSeconds(kindOf(action));
  return Result<ActionEstimate>::success(ActionEstimate{cost, 0.0, cost});
}

// What it charges depends on the kind alone, so its least is what it charges.
double TripCountCost::leastSeconds(ActionKind kind) const {
  return (endsInGrasp(kind) ? 1.0 : 0.0) + (kind == ActionKind::Grasp ? 0.0 : kPartWeight);
}

}  // namespace busboy
