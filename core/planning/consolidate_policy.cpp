#include "planning/consolidate_policy.h"

#include "common/check.h"
#include "common/format.h"
#include "planning/nominal_outcome.h"
#include "planning/trip_candidates.h"

#include <algorithm>

namespace busboy {

std::optional<Decision> ConsolidatePolicy::propose(const TableState& observed, Rng& /*rng*/,
                                                   const Exclusions& excluded) const {
  requireItems(observed);
  if (excluded.empty()) return decideFromPlan(planClearing(observed, model_, cost_, options_));
  // The trips that can go first (nothing blocks them) and do not start with a skipped choice.
  std::vector<TripCandidate> firsts =
      tripCandidates(observed, model_, cost_, candidatesFor(observed, options_));
  std::erase_if(firsts, [&](const TripCandidate& c) {
    return c.blocked_by != 0 || excluded.excludes(c.actions[0]);
  });
  std::sort(firsts.begin(), firsts.end(), [](const TripCandidate& a, const TripCandidate& b) {
    return a.expected_seconds < b.expected_seconds;
  });
  if (firsts.size() > kExcludedAlternatives) firsts.resize(kExcludedAlternatives);
  std::optional<Plan> best;
  for (const TripCandidate& first : firsts) {
    TableState after = observed;
    Plan whole;
    for (std::size_t a = 0; a < first.actions.size(); ++a) {
      whole.steps.push_back(PlanStep{first.actions[a], first.estimates[a],
                                     whatTheGraspTakes(after, first.actions[a]).lifted});
      after = applyNominal(after, first.actions[a]);
    }
    const Plan rest = planClearing(after, model_, cost_, options_);
    whole.steps.insert(whole.steps.end(), rest.steps.begin(), rest.steps.end());
    whole.expected_seconds = first.expected_seconds + rest.expected_seconds;
    whole.trips = first.trips + rest.trips;
    whole.items = first.items + rest.items;
    whole.lower_bound_seconds = whole.expected_seconds;
    whole.exact = false;
    whole.method = "with skipped choices";
    if (!best || whole.expected_seconds < best->expected_seconds) best = std::move(whole);
  }
  if (!best) return std::nullopt;
  return decideFromPlan(std::move(*best));
}

std::optional<Decision> ConsolidatePolicy::decideFromPlan(Plan whole) const {
  BUSBOY_CHECK(!whole.steps.empty(), "the consolidate plan of a non-empty table has no step");
  const PlanStep& first = whole.steps.front();
  const std::string what = finalGrasp(first.action)
                               ? std::string(actionName(first.action)) + " of " +
                                     std::to_string(first.binned.size()) + " item(s)"
                               : "stack to build a unit a later trip takes";
  std::string reason =
      "consolidate: " + what + ", step 1 of " + std::to_string(whole.steps.size()) + " (" +
      std::to_string(whole.trips) + " trips); plan " + formatFixed(whole.expected_seconds, 1) +
      " s expected, " + formatFixed(whole.objectsPerTrip(), 2) + " objects per trip, " +
      (whole.exact ? std::string("optimal")
       : whole.method == "anytime"
           ? "within " + formatFixed(100.0 * whole.gapToBound(), 1) + "% of the bound"
           : "best without the skipped choices");
  Action action = first.action;
  return Decision{std::move(action), std::move(reason),
                  std::make_shared<const Plan>(std::move(whole))};
}

}  // namespace busboy
