// A bare pull from beyond a chain's nearest stacks (CandidateOptions::far_pulls), on a table
// found by optimum_scan (six items, seed 2, within 0.34 m, draw 623), where findOptimum and
// consolidate were 0.94% above the least time without it; and a bare stack from beyond them
// (CandidateOptions::far_chain_stacks), on another (six items, seed 4, within 0.30 m, draw
// 1712), where findOptimum was 0.20% above it.
#include <gtest/gtest.h>

#include <variant>

#include "planning/clearing_planner.h"
#include "planning/trip_candidates.h"
#include "planning_costs.h"
#include "reference_comparison.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::model;

// Three bowls and three forks. The least time stacks f3 onto f5, pulls the far bowl b1 toward
// b0, which leaves it beside f4, pull-grasps b2 toward b0 with b0, then stacks the two forks onto
// f4 and grasps the three with b1: 49.131 s. b1 is the fifth stack nearest to f5, beyond the
// chain's three; without it the least was 49.593 s.
TableState farBowl() {
  return test::stacks(
      {{test::bowl("b0", 0x1.dc3de1642608fp-3, 0x1.3172c0a6bd4b6p-4)},
       {test::bowl("b1", -0x1.a3003b3a114p-4, 0x1.3bcef5639e1dfp-2)},
       {test::bowl("b2", 0x1.4d850b8a3233ap-3, -0x1.18a892d06b0ecp-2)},
       {test::fork("f3", -0x1.4cc7e9c86554dp-2, 0x1.4a2496b80a369p-4, 0x1.1924b52009545p+1)},
       {test::fork("f4", 0x1.06b39f260505dp-4, 0x1.679479b63f805p-7, 0x1.036429f7e8dc3p+2)},
       {test::fork("f5", -0x1.a077c98efc19ap-5, -0x1.b1d7b83662175p-4, 0x1.2a4b254334aep-4)}});
}

// findOptimum's candidates for the table, with far pulls or without.
CandidateOptions widest(bool far_pulls) {
  CandidateOptions options = optimumCandidates(farBowl(), PlannerOptions{});
  options.far_pulls = far_pulls;
  return options;
}

// The trip of three actions that stacks f3 onto f5, pulls b1 toward b0 and ends with a grasp
// that takes b1.
bool hasTheFarPullTrip(const std::vector<TripCandidate>& trips) {
  for (const TripCandidate& t : trips) {
    if (t.actions.size() != 3) continue;
    const auto* stack = std::get_if<StackMove>(&t.actions[0]);
    const auto* pull = std::get_if<Pull>(&t.actions[1]);
    if (stack != nullptr && pull != nullptr && stack->moved == "f3" && stack->onto == "f5" &&
        pull->moved == "b1" && pull->toward == "b0" && (t.takes & stackBit(1)) != 0)
      return true;
  }
  return false;
}

TEST(FarPulls, AFarBowlPulledTowardAnotherIsGraspedWithAStackOfForks) {
  const test::ReferenceComparison c = test::ReferenceChecker().compare(farBowl());
  const auto* pull = test::referenceAction<Pull>(c, 1);
  ASSERT_NE(pull, nullptr);
  EXPECT_EQ(pull->moved, "b1");
  EXPECT_NEAR(c.reference.expected_seconds, 49.1306, 1e-4);
  EXPECT_EQ(test::offTheLeastTime(c), "");
}

// The first bare stack costs more than f3's own trip: with two forks on it f4 is not within the
// bowl's grasp height window, with three it is. Consolidate's rule for such dear stacks
// (chain_only_when_cheaper) did not see that window and cleared the table 6.2% above the least
// time; it now starts the chain.
TEST(FarPulls, ADearForkStackStartsAChainWhenTheForksItBuildsReachAPulledBowlsWindow) {
  const TableState scene = farBowl();
  const test::ReferenceComparison c = test::ReferenceChecker().compare(scene);
  const Plan& fastest = c.optimum.fastest;
  ASSERT_GE(fastest.steps.size(), 3u);
  const auto* bare = std::get_if<StackMove>(&fastest.steps[0].action);
  ASSERT_NE(bare, nullptr);
  const Item& moved = scene.item(*scene.locate(bare->moved));
  EXPECT_GT(fastest.steps[0].estimate.expected_seconds,
            planClearing(test::loose({moved}), model(), test::simpleCost(false)).expected_seconds)
      << "the first bare stack should cost more than the moved fork's own trip";
  EXPECT_NEAR(c.consolidate.time_s, c.reference.expected_seconds, 1e-6);
}

TEST(FarPulls, OnlyTheFarPullsMakeTheTripAndItsLeastTime) {
  const TableState scene = farBowl();
  const ActionCost& cost = test::simpleCost(false);
  EXPECT_TRUE(hasTheFarPullTrip(tripCandidates(scene, model(), cost, widest(true))));
  EXPECT_FALSE(hasTheFarPullTrip(tripCandidates(scene, model(), cost, widest(false))));
  const double least = test::leastSeconds(scene, widest(true));
  EXPECT_NEAR(least, findOptimum(scene, model(), cost).fastest.expected_seconds, 1e-6);
  EXPECT_GT(test::leastSeconds(scene, widest(false)), least + 0.4);
  // Consolidate's own candidates.
  CandidateOptions consolidate;
  EXPECT_NEAR(test::leastSeconds(scene, consolidate), least, 1e-6);
  consolidate.far_pulls = false;
  EXPECT_GT(test::leastSeconds(scene, consolidate), least + 0.4);
}

// Three cups and three forks. The least time stacks f3 into c0, stacks c1 into c2, pull-grasps
// c0 toward c2 with c2, then pull-grasps f4 toward f5: 48.754 s. c1 is the fifth stack nearest
// to c0, beyond the chain's three; the two cups alone are not within the window of the cup with
// a fork in it.
TableState farCup() {
  return test::stacks(
      {{test::cup("c0", 0x1.4c333c93c6c57p-3, 0x1.a254ccf57fbf7p-3)},
       {test::cup("c1", 0x1.5b72f5bf1e0f3p-5, -0x1.182c6ef059379p-2)},
       {test::cup("c2", -0x1.91cb24e10e4a6p-5, -0x1.832d89174137p-4)},
       {test::fork("f3", 0x1.117833ed5fe11p-2, 0x1.f2f69a28e4ba4p-4, 0x1.db986d4289915p+1)},
       {test::fork("f4", -0x1.6051bf981b24ap-4, -0x1.687866ba1915fp-3, 0x1.7d474597e4667p+2)},
       {test::fork("f5", -0x1.1a671cab7ecd8p-3, 0x1.ac50ba9020a48p-5, 0x1.acf05fe76481cp+1)}});
}

TEST(FarPulls, AFarCupStackedIntoANearOneIsPulledTogetherWithTheChainsUnit) {
  const TableState scene = farCup();
  const test::ReferenceComparison c = test::ReferenceChecker().compare(scene);
  const auto* second = test::referenceAction<StackMove>(c, 1);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->moved, "c1");
  EXPECT_NEAR(c.reference.expected_seconds, 48.7535, 1e-4);
  EXPECT_EQ(test::offTheLeastTime(c), "");
  CandidateOptions without = optimumCandidates(scene, PlannerOptions{});
  without.far_chain_stacks = false;
  EXPECT_GT(test::leastSeconds(scene, without), c.reference.expected_seconds + 0.05);
}

}  // namespace
}  // namespace busboy
