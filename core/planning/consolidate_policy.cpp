#include "planning/consolidate_policy.h"

#include "common/check.h"
#include "common/format.h"

namespace busboy {

Decision ConsolidatePolicy::decide(const TableState& observed, Rng& /*rng*/) const {
  requireItems(observed);
  const Plan whole = plan(observed);
  BUSBOY_CHECK(!whole.steps.empty(), "the consolidate plan of a non-empty table has no step");
  const PlanStep& first = whole.steps.front();
  const std::string what = finalGrasp(first.action)
                               ? std::string(actionName(first.action)) + " of " + std::to_string(first.binned.size()) + " item(s)"
                               : "stack to build a unit a later trip takes";
  std::string reason = "consolidate: " + what + ", step 1 of " + std::to_string(whole.steps.size()) + " (" +
                       std::to_string(whole.trips) + " trips); plan " + formatFixed(whole.expected_seconds, 1) +
                       " s expected, " + formatFixed(whole.objectsPerTrip(), 2) + " objects per trip, " +
                       (whole.exact ? std::string("optimal")
                                    : "within " + formatFixed(100.0 * whole.gapToBound(), 1) + "% of the bound");
  return Decision{first.action, std::move(reason)};
}

}  // namespace busboy
