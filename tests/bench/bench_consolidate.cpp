// Planning time of the consolidate policy per decision: the first decision of a scene, the
// largest plan of its episode, and the mean over whole episodes (targets: at most 50 ms on Tier 1
// with the kinematic time model, at most 1 s on the 60-item banquet with the simple one, whose
// table the arm cannot reach). Run: build/bin/bench_consolidate
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "kinematics/robot_model.h"
#include "planning/consolidate_policy.h"
#include "scenario/banquet.h"
#include "sim/evaluation.h"
#include "sim/kinematic_time_model.h"
#include "sim/time_model_cost.h"

namespace busboy {
namespace {

void decisions(benchmark::State& state, const std::vector<TableState>& scenes,
               const TimeModel& time) {
  const PlanningModel& model = defaultPlanningModel();
  const TimeModelCost cost(time, model, NoiseModel{});
  const ConsolidatePolicy policy(model, cost);
  Rng rng(1);
  std::size_t i = 0;
  for (auto _ : state) {
    Decision d = policy.decide(scenes[i++ % scenes.size()], rng);
    benchmark::DoNotOptimize(d);
  }
}

// Every decision of whole Tier 1 episodes (noise on): the mean planning time per decision as the
// table empties, in milliseconds, in the counter ms_per_decision (an inverted rate, which
// Google Benchmark prints with an "s" suffix).
void BM_ConsolidateEpisodeTier1(benchmark::State& state) {
  const PlanningModel& model = defaultPlanningModel();
  const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()),
      KinematicTimeModel::Parameters{});
  const TimeModelCost cost(time, model, NoiseModel{});
  const ConsolidatePolicy policy(model, cost);
  const OutcomeSimulator simulator(model, NoiseModel{});
  const SceneSet scenes = generateTierScenes(Tier::One, 16, 1);
  EpisodeOptions options;
  options.record_actions = false;
  options.check_rules = false;
  double decisions = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % scenes.scenes.size();
    const RunMetrics r =
        runEpisode(scenes.scenes[k], policy, simulator, time, scenes.seeds[k], options);
    decisions += r.actions;
  }
  state.counters["ms_per_decision"] = benchmark::Counter(
      decisions / 1000.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ConsolidateDecisionTier1(benchmark::State& state) {
  const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()),
      KinematicTimeModel::Parameters{});
  decisions(state, generateTierScenes(Tier::One, 16, 1).scenes, time);
}

// With the bin 5 s away each way, where stacks built over two actions pay and are searched too.
void BM_ConsolidateDecisionTier1FarBin(benchmark::State& state) {
  KinematicTimeModel::Parameters far;
  far.bin_delay_s = 5.0;
  const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()), far);
  decisions(state, generateTierScenes(Tier::One, 16, 1).scenes, time);
}

void BM_ConsolidateDecisionTier2(benchmark::State& state) {
  const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()),
      KinematicTimeModel::Parameters{});
  decisions(state, generateTierScenes(Tier::Two, 16, 1).scenes, time);
}

void BM_ConsolidateDecisionBanquet(benchmark::State& state) {
  std::vector<TableState> scenes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) scenes.push_back(generateBanquet(seed));
  decisions(state, scenes, SimpleTimeModel{});
}

BENCHMARK(BM_ConsolidateDecisionTier1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConsolidateEpisodeTier1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConsolidateDecisionTier1FarBin)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConsolidateDecisionTier2)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConsolidateDecisionBanquet)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
