#include "reference_comparison.h"

#include "planning_costs.h"

namespace busboy::test {

ReferenceChecker::ReferenceChecker()
    : simulator_(model(), NoiseModel::off()), consolidate_(model(), simpleCost(false)) {}

ReferenceComparison ReferenceChecker::compare(const TableState& table,
                                              std::size_t max_expanded) const {
  const ActionCost& cost = simpleCost(false);
  ReferenceComparison out{
      exhaustiveOptimum(table, model(), cost, minSecondsPerStack(simpleTime().parameters()), 0.0,
                        max_expanded),
      findOptimum(table, model(), cost),
      {}};
  EpisodeOptions options;
  options.record_actions = false;
  out.consolidate = runEpisode(table, consolidate_, simulator_, simpleTime(), 1, options);
  return out;
}

}  // namespace busboy::test
