#include "reference_comparison.h"

#include <cmath>
#include <string>

#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning_costs.h"

namespace busboy::test {

std::string firstRefusedStep(const TableState& table, const Plan& plan) {
  TableState at = table;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Action& action = plan.steps[k].action;
    const Result<void> allowed = isAllowed(action, at, model());
    if (!allowed)
      return "step " + std::to_string(k + 1) + ", " + describe(action) + ": " + allowed.reason;
    at = applyNominal(at, action);
  }
  if (!at.empty())
    return "the plan leaves " + std::to_string(at.stacks().size()) + " stack(s) on the table";
  return {};
}

ReferenceChecker::ReferenceChecker()
    : simulator_(model(), NoiseModel::off()), consolidate_(model(), simpleCost(false)) {}

ReferenceComparison ReferenceChecker::compare(const TableState& table,
                                              std::size_t max_expanded) const {
  const ActionCost& cost = simpleCost(false);
  ReferenceComparison out{
      exhaustiveOptimum(table, model(), cost, minSecondsPerStack(simpleTime().parameters()), 0.0,
                        max_expanded),
      findOptimum(table, model(), cost),
      {},
      {}};
  for (const Plan* plan : {&out.optimum.fastest, &out.optimum.fewest_trips}) {
    if (out.optimum_refused.empty()) out.optimum_refused = firstRefusedStep(table, *plan);
  }
  EpisodeOptions options;
  options.record_actions = false;
  out.consolidate = runEpisode(table, consolidate_, simulator_, simpleTime(), 1, options);
  return out;
}

std::string offTheLeastTime(const ReferenceComparison& c) {
  if (!c.optimum_refused.empty())
    return "the rules refuse findOptimum's plan: " + c.optimum_refused;
  const double least = c.reference.expected_seconds;
  const auto off = [&](const char* who, double seconds) {
    return std::abs(seconds - least) > 1e-6
               ? std::string(who) + " takes " + std::to_string(seconds) + " s, the least is " +
                     std::to_string(least) + " s"
               : std::string();
  };
  const std::string optimum = off("findOptimum", c.optimum.fastest.expected_seconds);
  return optimum.empty() ? off("consolidate", c.consolidate.time_s) : optimum;
}

}  // namespace busboy::test
