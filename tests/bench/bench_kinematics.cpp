// Speed of the kinematic model: one closed-form IK solve (all eight branches, and one alone), and
// one primitive expanded into its motion and timed. Run: build/bin/bench_kinematics
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "common/rng.h"
#include "execution/cell_motion.h"
#include "kinematics/inverse_kinematics.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/kinematic_time_model.h"

namespace busboy {
namespace {

std::vector<Eigen::Isometry3d> reachablePoses(const RobotModel& robot, std::size_t n) {
  Rng rng(7);
  std::vector<Eigen::Isometry3d> poses;
  while (poses.size() < n) {
    JointVector q{};
    for (double& v : q) v = rng.uniform(-3.1, 3.1);
    poses.push_back(toolPose(robot, q));
  }
  return poses;
}

void BM_InverseKinematics(benchmark::State& state) {
  const RobotModel robot = defaultCellRobot();
  const auto poses = reachablePoses(robot, 256);
  std::size_t i = 0;
  for (auto _ : state) {
    IkResult r = inverseKinematics(robot, poses[i++ % poses.size()]);
    benchmark::DoNotOptimize(r.solutions.data());
  }
}

// One branch alone, as the planner's moves solve it.
void BM_InverseKinematicsOneBranch(benchmark::State& state) {
  const RobotModel robot = defaultCellRobot();
  const auto poses = reachablePoses(robot, 256);
  const IkBranch branch{1, 1, 1};
  const JointVector current{};
  std::size_t i = 0;
  for (auto _ : state) {
    auto q = solveInBranch(robot, poses[i++ % poses.size()], branch, current);
    benchmark::DoNotOptimize(q);
  }
}

void BM_ForwardKinematics(benchmark::State& state) {
  const RobotModel robot = defaultCellRobot();
  Rng rng(3);
  JointVector q{};
  for (double& v : q) v = rng.uniform(-3.1, 3.1);
  for (auto _ : state) {
    Eigen::Isometry3d t = toolPose(robot, q);
    benchmark::DoNotOptimize(t);
    q[0] += 1e-9;
  }
}

// The Stack policy's first decision on Tier-1 scenes (a stack-grasp: 14 moves), expanded and
// timed, with the checkpoint spacing the time model uses (state.range(0) in mm).
void BM_ExpandStackGrasp(benchmark::State& state) {
  const double spacing = static_cast<double>(state.range(0)) / 1000.0;
  const auto motion =
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell(), MotionLimits{},
                                         GripperTiming{}, MotionClearances{}, spacing);
  const auto policy = makePolicy("stack");
  std::vector<std::pair<TableState, Action>> cases;
  for (std::uint64_t seed = 1; seed <= 32; ++seed) {
    TableState scene = generateScene(Tier::One, seed);
    Rng rng(seed);
    Action action = policy->decide(scene, rng).action;
    cases.emplace_back(std::move(scene), std::move(action));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [scene, action] = cases[i++ % cases.size()];
    Result<MotionPlan> plan = motion->expand(action, scene);
    benchmark::DoNotOptimize(plan.value);
  }
}

BENCHMARK(BM_InverseKinematics);
BENCHMARK(BM_InverseKinematicsOneBranch);
BENCHMARK(BM_ForwardKinematics);
BENCHMARK(BM_ExpandStackGrasp)->Arg(50)->Arg(5)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace busboy

BENCHMARK_MAIN();
