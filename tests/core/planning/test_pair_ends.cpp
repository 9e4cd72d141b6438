// The ends of interleaved pairs (interleaved_trips.cpp) that are dominated on their own
// (CandidateOptions::pair_ends), on a table found by optimum_scan (six items, seed 4, within
// 0.30 m, draw 5718), where findOptimum and consolidate were 2.8% above the least time without
// them.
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

// Three bowls and three forks. The least time stacks f5 onto f3, which takes it out of the
// corridor of b0's pull toward b2; pulls b0 toward b2, which leaves it beside b1; stacks f4 onto
// the two forks and grasps the three with b2; then grasps b0 with b1: 44.251 s. The fork trip
// alone is dominated by f4 onto f3, then f5 onto f4, which leaves f5 in the corridor; nor can the
// bowl's trip go first, as f5 is in its way, nor the fork trip, which takes the b2 the pull goes
// toward.
TableState forkInThePull() {
  return test::stacks(
      {{test::bowl("b0", -0x1.6b2d35c632528p-4, -0x1.f654762dd46cdp-3)},
       {test::bowl("b1", 0x1.70c647c370052p-3, -0x1.d1a247848e53ep-3)},
       {test::bowl("b2", 0x1.66530d2d3c6bbp-4, 0x1.6f678e8da213ep-5)},
       {test::fork("f3", -0x1.1eb3ef97baefcp-6, 0x1.53d60a19897d3p-4, 0x1.53ffccf9875ap-1)},
       {test::fork("f4", -0x1.cc02f3894f434p-4, 0x1.c65553eb6bd4cp-3, 0x1.4c0db7de7a54dp+0)},
       {test::fork("f5", -0x1.e1ef3c9e36c52p-7, -0x1.ac9c10f7b32aap-5, 0x1.921dc5ac43d8dp+1)}});
}

CandidateOptions withPairEnds(bool pair_ends) {
  CandidateOptions options = optimumCandidates(forkInThePull(), PlannerOptions{});
  options.pair_ends = pair_ends;
  return options;
}

// The pair that stacks f5 onto f3, then pulls b0 toward b2 and grasps it with b1 (a trip of
// two actions), then stacks f4 onto the forks and grasps them with b2.
bool hasThePair(const std::vector<TripCandidate>& trips) {
  for (const TripCandidate& t : trips) {
    if (t.trips != 2 || t.actions.size() != 4) continue;
    const auto* bare = std::get_if<StackMove>(&t.actions[0]);
    const auto* pull = std::get_if<Pull>(&t.actions[1]);
    const auto* end = std::get_if<StackGrasp>(&t.actions[3]);
    if (bare != nullptr && pull != nullptr && end != nullptr && bare->moved == "f5" &&
        bare->onto == "f3" && pull->moved == "b0" && pull->toward == "b2" &&
        end->stack.moved == "f4")
      return true;
  }
  return false;
}

TEST(PairEnds, AForkStackedOutOfABowlsPullIsTheStartOfAPair) {
  const test::ReferenceComparison c = test::ReferenceChecker().compare(forkInThePull());
  const auto* bare = test::referenceAction<StackMove>(c, 0);
  ASSERT_NE(bare, nullptr);
  EXPECT_EQ(bare->moved, "f5");
  EXPECT_NEAR(c.reference.expected_seconds, 44.2511, 1e-4);
  EXPECT_EQ(test::offTheLeastTime(c), "");
}

TEST(PairEnds, OnlyTheDominatedEndMakesThePairAndTheLeastTime) {
  const TableState scene = forkInThePull();
  const ActionCost& cost = test::simpleCost(false);
  EXPECT_TRUE(hasThePair(tripCandidates(scene, model(), cost, withPairEnds(true))));
  EXPECT_FALSE(hasThePair(tripCandidates(scene, model(), cost, withPairEnds(false))));
  const double least = test::leastSeconds(scene, withPairEnds(true));
  EXPECT_GT(test::leastSeconds(scene, withPairEnds(false)), least * 1.02);
  // Consolidate's own candidates.
  CandidateOptions consolidate;
  EXPECT_NEAR(test::leastSeconds(scene, consolidate), least, 1e-6);
  consolidate.pair_ends = false;
  EXPECT_GT(test::leastSeconds(scene, consolidate), least * 1.02);
}

}  // namespace
}  // namespace busboy
