#include "planning/action_cost.h"

namespace busboy {

Result<ActionEstimate> TripCountCost::estimate(const Action& action,
                                               const TableState& /*before*/) const {
  double cost = finalGrasp(action) ? 1.0 : 0.0;
  if (!std::holds_alternative<Grasp>(action)) cost += kPartWeight;
  return Result<ActionEstimate>::success(ActionEstimate{cost, 0.0, cost});
}

double TripCountCost::leastSeconds(ActionKind kind) const {
  const bool grasp =
      kind == ActionKind::Grasp || kind == ActionKind::PullGrasp || kind == ActionKind::StackGrasp;
  return (grasp ? 1.0 : 0.0) + (kind == ActionKind::Grasp ? 0.0 : kPartWeight);
}

}  // namespace busboy
