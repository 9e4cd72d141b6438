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

// The kinematic model with a cell of its own, so that its memo of moves (CellMotion::time)
// starts empty.
std::unique_ptr<TimeModel> freshKinematic(double bin_delay_s) {
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = bin_delay_s;
  return std::make_unique<KinematicTimeModel>(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()), p);
}

// Each decision cold: the time model is made afresh (untimed) before it, so no move is
// remembered from an earlier iteration's decision of the same scene.
template <typename MakeTime>
void decisions(benchmark::State& state, const std::vector<TableState>& scenes,
               const MakeTime& make_time) {
  const PlanningModel& model = defaultPlanningModel();
  Rng rng(1);
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::unique_ptr<TimeModel> time = make_time();
    const TimeModelCost cost(*time, model, NoiseModel{});
    const ConsolidatePolicy policy(model, cost);
    state.ResumeTiming();
    Decision d = policy.decide(scenes[i++ % scenes.size()], rng);
    benchmark::DoNotOptimize(d);
  }
}

// Every decision of whole Tier 1 episodes (noise on): the mean planning time per decision as the
// table empties, in milliseconds, in the counter ms_per_decision (an inverted rate, which
// Google Benchmark prints with an "s" suffix).
void BM_ConsolidateEpisodeTier1(benchmark::State& state) {
  const PlanningModel& model = defaultPlanningModel();
  const OutcomeSimulator simulator(model, NoiseModel{});
  const SceneSet scenes = generateTierScenes(Tier::One, 16, 1);
  EpisodeOptions options;
  options.record_actions = false;
  options.check_rules = false;
  double decisions = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    // Each episode with an empty memo of moves, as a run of its own (its decisions share it).
    state.PauseTiming();
    const std::unique_ptr<TimeModel> time = freshKinematic(0.0);
    const TimeModelCost cost(*time, model, NoiseModel{});
    const ConsolidatePolicy policy(model, cost);
    state.ResumeTiming();
    const std::size_t k = i++ % scenes.scenes.size();
    const RunMetrics r =
        runEpisode(scenes.scenes[k], policy, simulator, *time, scenes.seeds[k], options);
    decisions += r.actions;
  }
  state.counters["ms_per_decision"] = benchmark::Counter(
      decisions / 1000.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ConsolidateDecisionTier1(benchmark::State& state) {
  decisions(state, generateTierScenes(Tier::One, 16, 1).scenes, [] { return freshKinematic(0.0); });
}

// With the bin 5 s away each way, where stacks built over two actions pay and are searched too.
void BM_ConsolidateDecisionTier1FarBin(benchmark::State& state) {
  decisions(state, generateTierScenes(Tier::One, 16, 1).scenes, [] { return freshKinematic(5.0); });
}

void BM_ConsolidateDecisionTier2(benchmark::State& state) {
  decisions(state, generateTierScenes(Tier::Two, 16, 1).scenes, [] { return freshKinematic(0.0); });
}

void BM_ConsolidateDecisionBanquet(benchmark::State& state) {
  std::vector<TableState> scenes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) scenes.push_back(generateBanquet(seed));
  decisions(state, scenes,
            [] { return std::unique_ptr<TimeModel>(std::make_unique<SimpleTimeModel>()); });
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
