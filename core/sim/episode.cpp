#include "sim/episode.h"

#include <stdexcept>

#include "run/clearing_run.h"
#include "sim/simulated_cell.h"

namespace busboy {

RunMetrics runEpisode(Cell& cell, const Policy& policy, const PlanningModel& rules,
                      std::uint64_t seed, const EpisodeOptions& options) {
  RunSettings settings;
  settings.mode = RunMode::Auto;
  settings.seed = seed;
  settings.actions_per_item = options.actions_per_item;
  settings.min_actions = options.min_actions;
  settings.rules = options.check_rules ? &rules : nullptr;
  settings.record_actions = options.record_actions;
  settings.publish = false;
  settings.faults = FaultHandling::EndRun;
  ClearingRun run(cell, policy, settings);
  RunMetrics metrics = run.run();
  if (metrics.fault)
    throw std::runtime_error("episode " + std::to_string(seed) + ": " + *metrics.fault);
  return metrics;
}

RunMetrics runEpisode(const TableState& scene, const Policy& policy,
                      const OutcomeSimulator& simulator, const TimeModel& time_model,
                      std::uint64_t seed, const EpisodeOptions& options) {
  SimulatedCellOptions cell_options;
  cell_options.time_model = &time_model;
  cell_options.record_world = options.record_actions;
  SimulatedCell cell(scene, simulator, seed, std::move(cell_options));
  return runEpisode(cell, policy, simulator.model(), seed, options);
}

}  // namespace busboy
