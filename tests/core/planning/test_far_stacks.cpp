// A stack moved from far across the table onto one where the trip's grasp takes it
// (CandidateOptions::far_stacks): evaluation scenes where consolidate, noise off, was above
// findOptimum's least time, whose candidates take every stack as a partner.
#include <gtest/gtest.h>

#include <cstdint>

#include "planning/clearing_planner.h"
#include "planning_costs.h"
#include "scenario/tiers.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::model;

double consolidateSeconds(const TableState& scene, bool far_stacks) {
  PlannerOptions options;
  options.candidates.far_stacks = far_stacks;
  return planClearing(scene, model(), test::simpleCost(false), options).expected_seconds;
}

// Consolidate's plan of the scene takes findOptimum's least time, and at least `without` more
// without far_stacks (seconds).
void expectTheLeastOnlyWithFarStacks(Tier tier, std::uint64_t seed, double without) {
  const TableState scene = generateScene(tier, seed);
  const double least =
      findOptimum(scene, model(), test::simpleCost(false)).fastest.expected_seconds;
  EXPECT_NEAR(consolidateSeconds(scene, true), least, 1e-6);
  EXPECT_GT(consolidateSeconds(scene, false), least + without);
}

// Tier 1, scene 76 of busboy-eval's seed 1: a spoon stacked onto a fork, the two onto another
// fork across the table, and the three grasped with the bowl beside it. Consolidate planned
// 80.66 s without the unit's stack beyond its four nearest stacks, 3.2% above the least.
TEST(FarStacks, ABuiltUnitGoesOntoAStackAcrossTheTable) {
  expectTheLeastOnlyWithFarStacks(Tier::One, 6547811414076803826ULL, 1.0);
}

// Tier 2, scene 89: a cup pulled toward a bowl, then a bowl from the far side stacked onto the
// stack of two bowls the cup now reaches, and the four grasped together. 0.65% above without.
TEST(FarStacks, AStackFromAfarGoesBesideAPulledOne) {
  expectTheLeastOnlyWithFarStacks(Tier::Two, 4641691198355574806ULL, 0.1);
}

}  // namespace
}  // namespace busboy
