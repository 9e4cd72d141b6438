#include "sim/episode.h"

#include <algorithm>

#include "common/check.h"
#include "common/log.h"
#include "planning/rules.h"

namespace busboy {

EpisodeResult runEpisode(const TableState& scene, const Policy& policy,
                         const OutcomeSimulator& simulator, const TimeModel& time_model,
                         std::uint64_t seed, const EpisodeOptions& options,
                         StateObserver* observer) {
  TimedRunner runner(time_model);
  return runEpisode(scene, policy, simulator, runner, seed, options, observer);
}

EpisodeResult runEpisode(const TableState& scene, const Policy& policy,
                         const OutcomeSimulator& simulator, ActionRunner& runner,
                         std::uint64_t seed, const EpisodeOptions& options,
                         StateObserver* observer) {
  GroundTruthObserver ground_truth;
  StateObserver& sees = observer ? *observer : ground_truth;
  EpisodeResult result;
  result.policy = std::string(policy.name());
  result.seed = seed;
  result.items = static_cast<int>(scene.itemCount());
  Rng policy_rng(mixSeed(seed, "policy"));
  Rng outcome_rng(mixSeed(seed, "outcome"));
  Rng observer_rng(mixSeed(seed, "observer"));
  const int max_actions = std::max(options.min_actions, options.actions_per_item * result.items);

  TableState truth = scene;
  while (!truth.empty() && result.actions < max_actions) {
    const TableState observed = sees.observe(truth, observer_rng);
    if (observed.empty()) break;  // nothing seen, nothing to do
    Decision decision = policy.decide(observed, policy_rng);
    if (options.check_rules) {
      const Verdict verdict = isAllowed(decision.action, observed, simulator.model());
      BUSBOY_CHECK(verdict.allowed, "policy '" + result.policy + "' proposed a forbidden action: " +
                                        describe(decision.action) + ": " + verdict.reason);
    }
    // Executed as planned, in the state it was decided in.
    const double seconds = runner.run(decision.action, observed);
    const std::optional<Action> grounded = sees.ground(decision.action, truth);
    StepOutcome outcome;
    if (grounded) {
      outcome = simulator.apply(truth, *grounded, outcome_rng);
    } else {
      outcome.state = truth;  // the gripper met nothing where the item was seen
      outcome.events.push_back("nothing there: " + describe(decision.action));
    }
    sees.acted(decision.action, observed);
    ++result.actions;
    result.trips += outcome.trips;
    result.binned += static_cast<int>(outcome.binned.size());
    result.dropped += static_cast<int>(outcome.dropped.size());
    result.time_s += seconds;
    truth = outcome.state;
    if (options.record_actions) {
      result.records.push_back(ActionRecord{std::move(decision), std::move(outcome), seconds});
    }
  }
  result.left_on_table = static_cast<int>(truth.itemCount());
  result.failures = result.dropped + result.left_on_table;
  result.cleared = result.binned == result.items;
  result.opt = result.trips > 0 ? static_cast<double>(result.binned) / result.trips : 0.0;
  if (result.left_on_table > 0) {
    log(LogLevel::Warning, "episode " + std::to_string(seed) + " (" + result.policy + "): " +
                               std::to_string(result.left_on_table) + " item(s) left after " +
                               std::to_string(result.actions) + " actions");
  }
  return result;
}

}  // namespace busboy
