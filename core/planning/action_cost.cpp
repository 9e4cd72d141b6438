#include "planning/action_cost.h"

namespace busboy {

Result<ActionEstimate> TripCountCost::estimate(const Action& action,
                                               const TableState& /*before*/) const {
  double cost = finalGrasp(action) ? 1.0 : 0.0;
  if (!std::holds_alternative<Grasp>(action)) cost += kPartWeight;
  return Result<ActionEstimate>::success(ActionEstimate{cost, 0.0, cost});
}

}  // namespace busboy
