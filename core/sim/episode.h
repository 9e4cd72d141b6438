// One episode: a scene cleared by a policy on the simulated cell, action by action,
// re-perceiving after each one as the paper does (UpdateStateFromImage). A thin loop over the
// clearing run (run/clearing_run.h) in Auto mode, with no operator: batch evaluation and the
// console share one engine.
#pragma once

#include <cstdint>

#include "planning/policy.h"
#include "run/cell.h"
#include "run/run_metrics.h"
#include "sim/outcome_simulator.h"
#include "sim/time_model.h"

namespace busboy {

struct EpisodeOptions {
  // The episode stops after max(min_actions, actions_per_item * items) actions; whatever is
  // still on the table then counts as failures.
  int actions_per_item = 3;
  int min_actions = 10;
  // Check every decision against the rules (a forbidden action is a bug: InternalError).
  bool check_rules = true;
  // Keep the per-action records (states included); batch evaluation turns this off.
  bool record_actions = true;
};

// The episode on `cell`, in Auto mode with no operator. `rules` are what the decisions are
// checked against (with options.check_rules). Throws std::runtime_error with the fault's message
// when a device faults (there is no one to acknowledge it).
RunMetrics runEpisode(Cell& cell, const Policy& policy, const PlanningModel& rules,
                      std::uint64_t seed, const EpisodeOptions& options = {});
// The same on the simulated cell that sees the truth, with the action times from a time model.
RunMetrics runEpisode(const TableState& scene, const Policy& policy,
                      const OutcomeSimulator& simulator, const TimeModel& time_model,
                      std::uint64_t seed, const EpisodeOptions& options = {});

}  // namespace busboy
