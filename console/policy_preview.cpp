#include "policy_preview.h"

#include "planning/policy.h"
#include "sim/episode.h"
#include "sim/outcome_simulator.h"
#include "sim/time_model_cost.h"

namespace busboy {

std::vector<PolicyPreview> previewPolicies(const TableState& perceived,
                                           std::span<const std::string_view> policies,
                                           const TimeModel& time_model, const PlanningModel& model,
                                           std::uint64_t seed, double drop_penalty_s) {
  const NoiseModel exact = NoiseModel::off();
  const OutcomeSimulator simulator(model, exact);
  const TimeModelCost cost(time_model, model, exact, drop_penalty_s);
  EpisodeOptions options;
  options.record_actions = false;
  std::vector<PolicyPreview> rows;
  for (const std::string_view name : policies) {
    const auto policy = makePolicy(name, model, &cost);
    PolicyPreview row;
    row.policy = std::string(name);
    if (!perceived.empty()) {
      const RunMetrics m = runEpisode(perceived, *policy, simulator, time_model, seed, options);
      row.time_s = m.time_s;
      row.actions = m.actions;
      row.trips = m.trips;
      row.opt = m.opt;
      row.cleared = m.cleared;
    } else {
      row.cleared = true;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace busboy
