// Speed of batch evaluation: episodes per second on one thread, the figure that says how far
// the policies can be evaluated at scale, with the kinematic time model busboy-eval uses by
// default (and the simple one for comparison). Run: build/bin/bench_episodes
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/evaluation.h"
#include "sim/kinematic_time_model.h"

namespace busboy {
namespace {

// Episodes of one tier and policy, the scenes generated once up front as busboy-eval does.
void episodes(benchmark::State& state, Tier tier, const char* policy_name, bool noise,
              bool check_rules, bool kinematic = true) {
  const PlanningModel& model = defaultPlanningModel();
  const SceneSet scenes = generateTierScenes(tier, 64, 1, model.cell);
  const auto policy = makePolicy(policy_name, model);
  const OutcomeSimulator simulator(model, noise ? NoiseModel{} : NoiseModel::off());
  const SimpleTimeModel simple;
  const KinematicTimeModel kinematics(
      std::make_shared<const CellMotion>(defaultCellRobot(), model.cell),
      KinematicTimeModel::Parameters{});
  const TimeModel& time_model = kinematic ? static_cast<const TimeModel&>(kinematics) : simple;
  EpisodeOptions options;
  options.record_actions = false;
  options.check_rules = check_rules;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % scenes.scenes.size();
    RunMetrics r =
        runEpisode(scenes.scenes[k], *policy, simulator, time_model, scenes.seeds[k], options);
    benchmark::DoNotOptimize(r.trips);
  }
  state.counters["episodes_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Tier2StackEpisode(benchmark::State& s) { episodes(s, Tier::Two, "stack", true, true); }
void BM_Tier2StackEpisodeNoRuleCheck(benchmark::State& s) {
  episodes(s, Tier::Two, "stack", true, false);
}
void BM_Tier2StackEpisodeSimpleTime(benchmark::State& s) {
  episodes(s, Tier::Two, "stack", true, true, false);
}
void BM_Tier2PullEpisode(benchmark::State& s) { episodes(s, Tier::Two, "pull", true, true); }
void BM_Tier2RandomEpisode(benchmark::State& s) { episodes(s, Tier::Two, "random", true, true); }
void BM_Tier1StackEpisode(benchmark::State& s) { episodes(s, Tier::One, "stack", true, true); }

void BM_GenerateTier2Scene(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state) {
    TableState scene = generateScene(Tier::Two, ++seed);
    benchmark::DoNotOptimize(scene);
  }
}

BENCHMARK(BM_Tier2StackEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tier2StackEpisodeNoRuleCheck)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tier2StackEpisodeSimpleTime)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tier2PullEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tier2RandomEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tier1StackEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GenerateTier2Scene)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
