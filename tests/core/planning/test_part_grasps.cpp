// Grasps of part of a stack (CandidateOptions::part_grasps): a stack of two items is split into
// its top item and the rest, each with a bit of its own, so that a plan can take the top in one
// trip and the rest in another. Tables found by optimum_scan (nested mix, seed 4, within
// 0.30 m), where findOptimum and consolidate were up to 3.2% above the least time without them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <variant>

#include "planning/clearing_planner.h"
#include "planning/trip_candidates.h"
#include "planning_costs.h"
#include "reference_comparison.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::model;
using ::testing::HasSubstr;

// A bowl b0 with a cup in it (b0t), two cups and another bowl. The least time stacks the cup
// out of its bowl onto c1 and grasps the two with c2, then grasps the bowl with b3: 29.564 s,
// where taking the bowl and its cup whole came to 30.500 s (3.2% more).
TableState cupInABowl() {
  const double x = -0x1.7b305bea7147ep-3;
  const double y = 0x1.b2c4d74fa324p-3;
  return test::stacks({{test::bowl("b0", x, y), test::cup("b0t", x, y)},
                       {test::cup("c1", -0x1.6611bab252ep-4, -0x1.aa67c5c344616p-5)},
                       {test::cup("c2", 0x1.379a48c2e684ep-4, -0x1.36fbb8432d47ep-4)},
                       {test::bowl("b3", 0x1.0d82fb0510646p-5, 0x1.2c48aad12e76bp-2)}});
}

TEST(PartGrasps, ACupTakenOutOfItsBowlIsGraspedWithTwoCupsAndTheBowlWithABowl) {
  const test::ReferenceComparison c = test::ReferenceChecker().compare(cupInABowl());
  const auto* first = test::referenceAction<StackGrasp>(c, 0);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->stack.moved, "b0t");
  EXPECT_EQ(test::offTheLeastTime(c), "");
  EXPECT_NEAR(c.reference.expected_seconds, 29.5637, 1e-4);
}

// A cup c0 with a fork in it (c0t), a fork f1, a cup and a bowl. The least time stacks f1 onto
// the fork in the cup and grasps the two forks from the cup's top with b3, then pulls the cup
// to c2 and grasps the two: a grasp of a stack's top part after a stack onto it.
TEST(PartGrasps, AForkStackedOntoTheForkInACupIsGraspedFromTheTopWithABowl) {
  const double x = 0x1.afc8fb6cc5085p-3;
  const double y = -0x1.b334406aa4787p-3;
  const TableState scene = test::stacks(
      {{test::cup("c0", x, y), test::fork("c0t", x, y, 0x1.86099a0b36d15p+0)},
       {test::fork("f1", 0x1.dd3800e52c924p-4, -0x1.57499cbc42b94p-4, 0x1.dc0aee2e5fcafp+0)},
       {test::cup("c2", 0x1.75b3d2cf0c74dp-3, -0x1.044b8d88f78c6p-6)},
       {test::bowl("b3", 0x1.1576e386843e8p-4, -0x1.224b2f866a6f2p-2)}});
  const test::ReferenceComparison c = test::ReferenceChecker().compare(scene);
  const auto* first = test::referenceAction<StackGrasp>(c, 0);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->stack.moved, "f1");
  EXPECT_EQ(first->grasp.targets.front(), "c0t");  // from the top part up
  EXPECT_EQ(test::offTheLeastTime(c), "");
}

TEST(PartGrasps, TheTopHasABitOfItsOwnAndTheRestWaitsForIt) {
  const TableState scene = cupInABowl();
  const std::vector<TripCandidate> all =
      tripCandidates(scene, model(), test::simpleCost(false), CandidateOptions{});
  const StackSet stacks = 0b1111;
  const StackSet top = 0b10000;  // the first bit after the four stacks
  bool top_alone = false;
  bool whole = false;
  bool rest = false;
  for (const TripCandidate& c : all) {
    EXPECT_EQ(c.takes & ~(stacks | top), 0u);
    // The bowl's bit never goes without its top's but in a trip that waits for the top.
    if ((c.takes & 0b1) != 0 && (c.takes & top) == 0) {
      EXPECT_NE(c.blocked_by & top, 0u);
    }
    if (c.takes == top && c.actions.size() == 1) top_alone = true;
    if (c.takes == (0b1 | top) && c.actions.size() == 1) whole = true;
    if (c.takes == 0b1 && c.blocked_by == top) rest = true;
  }
  EXPECT_TRUE(top_alone) << "no grasp of the cup alone";
  EXPECT_TRUE(whole) << "no grasp of the bowl with its cup";
  EXPECT_TRUE(rest) << "no grasp of the bowl once its cup is gone";
  CandidateOptions whole_stacks;
  whole_stacks.part_grasps = false;
  for (const TripCandidate& c :
       tripCandidates(scene, model(), test::simpleCost(false), whole_stacks))
    EXPECT_EQ(c.takes & ~stacks, 0u);
}

TEST(PartGrasps, TheAnytimeSearchRefusesCandidatesThatSplitAStack) {
  const TableState scene = cupInABowl();
  const std::vector<TripCandidate> all =
      tripCandidates(scene, model(), test::simpleCost(false), CandidateOptions{});
  PlannerOptions anytime;
  anytime.exact_stack_limit = 2;
  try {
    (void)planFromCandidates(scene, all, anytime);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("part_grasps"));
    EXPECT_THAT(e.what(), HasSubstr("the table has 4"));
  }
  // planClearing turns them off there.
  const Plan plan = planClearing(scene, model(), test::simpleCost(false), anytime);
  EXPECT_EQ(plan.method, "anytime");
  EXPECT_EQ(plan.items, 5);
}

}  // namespace
}  // namespace busboy
