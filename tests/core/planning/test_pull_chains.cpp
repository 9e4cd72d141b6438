// Chained trips that start with a bare pull (CandidateOptions::chain_pulls, which findOptimum
// turns on, and consolidate makes where they open a grasp window): the pull, a second action
// where the pulled stack now stands, then a grasp that takes the pulled stack with what the
// second action built.
#include <gtest/gtest.h>

#include <variant>

#include "planning/clearing_planner.h"
#include "planning_costs.h"
#include "reference_comparison.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::model;

// The least time pulls the bowl b0 toward b1, stacks the fork f3 onto f5, which now lies within
// the jaws' reach of b0, then f4 onto those two, and grasps the three forks with b0: the second
// action is a stack of two other stacks beside the pulled one. Found by optimum_scan (six items,
// seed 1, within 0.26 m), where findOptimum was 4.1% above the least time while the pull could be
// followed only by the stack of b1 onto b0.
TEST(PullChains, AForkStackBesideAPulledBowlIsBuiltThenGraspedWithTheBowl) {
  const TableState scene = test::loose(
      {test::bowl("b0", -0x1.70996c92fa5e9p-3, -0x1.c90d33cd9d138p-11),
       test::bowl("b1", -0x1.1b0545621a9f8p-4, -0x1.eb9dc1faddcb1p-3),
       test::bowl("b2", 0x1.d958413373469p-3, 0x1.27da50e0194d5p-4),
       test::fork("f3", 0x1.589c4fcd9914ap-4, -0x1.f2be18639fcd3p-5, 0x1.e0d5582bbe77ap+1),
       test::fork("f4", 0x1.dfdd9dddd58cap-5, 0x1.33b0b4be7681ep-3, 0x1.2df902e09c7c9p+2),
       test::fork("f5", -0x1.da3bd13f92fbp-8, 0x1.8c3f5f73f95afp-8, 0x1.526d7411e090bp+1)});
  const test::ReferenceComparison c = test::ReferenceChecker().compare(scene);
  ASSERT_GE(c.reference.actions.size(), 3u);
  const auto* pull = std::get_if<Pull>(&c.reference.actions[0]);
  ASSERT_NE(pull, nullptr);
  EXPECT_EQ(pull->moved, "b0");
  const auto* second = std::get_if<StackMove>(&c.reference.actions[1]);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->moved, "f3");
  EXPECT_EQ(second->onto, "f5");
  EXPECT_EQ(c.optimum_refused, "");
  EXPECT_NEAR(c.optimum.fastest.expected_seconds, c.reference.expected_seconds, 1e-6);
  // Consolidate makes a chain after a pull where it opens a grasp window (pullOpensGraspWindow).
  EXPECT_NEAR(c.consolidate.time_s, c.optimum.fastest.expected_seconds, 1e-6);
}

}  // namespace
}  // namespace busboy
