// Speed of the console's "before choosing" panel: every policy simulated to the end from a table
// with noise off (the target: well under a second for a Tier 2 table).
// Run: build/bin/bench_preview
#include <benchmark/benchmark.h>

#include <memory>

#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "planning/policy.h"
#include "policy_preview.h"
#include "scenario/tiers.h"
#include "sim/kinematic_time_model.h"

namespace busboy {
namespace {

void previewAll(benchmark::State& state, Tier tier) {
  const KinematicTimeModel time_model(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()),
      KinematicTimeModel::Parameters{});
  std::vector<TableState> tables;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) tables.push_back(generateScene(tier, seed));
  std::size_t i = 0;
  for (auto _ : state) {
    auto rows = previewPolicies(tables[i++ % tables.size()], policyNames(), time_model,
                                defaultPlanningModel(), 1);
    benchmark::DoNotOptimize(rows);
  }
}

void BM_PreviewEveryPolicyTier2(benchmark::State& s) { previewAll(s, Tier::Two); }
void BM_PreviewEveryPolicyTier1(benchmark::State& s) { previewAll(s, Tier::One); }

BENCHMARK(BM_PreviewEveryPolicyTier2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PreviewEveryPolicyTier1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
