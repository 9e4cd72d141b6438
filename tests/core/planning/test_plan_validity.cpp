// The plans findOptimum and planClearing return are plans the rules allow, step after step, in
// the state each step leaves: an optimum that the cell cannot play is no bound on what it plays.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "planning/clearing_planner.h"
#include "planning/trip_candidates.h"
#include "planning_costs.h"
#include "reference_comparison.h"
#include "scenario/tiers.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::model;

// An interleaved pair whose trip between took the bowl that a later bare pull of the other
// trip went toward (found by optimum_scan, six items, seed 1, within 0.26 m): findOptimum's plan
// was 49.755 s, the rules refused its third step, and consolidate, which began that plan, took
// 52.173 s. The least time the rules allow is 49.271 s.
TEST(PlanValidity, NoTripBetweenTakesTheStackALaterPullOfTheOtherTripGoesToward) {
  const TableState scene = test::loose(
      {test::bowl("b0", 0x1.73afff9a00cddp-3, -0x1.630175192f53p-4),
       test::bowl("b1", -0x1.cdfd7061dfb9p-3, 0x1.8f3135b8633bp-4),
       test::bowl("b2", -0x1.bb083c2351529p-5, -0x1.af92b5d74707cp-3),
       test::fork("f3", 0x1.45c856ad2906ap-5, 0x1.351b7c2c488b3p-5, 0x1.4fa25e4948c8bp+2),
       test::fork("f4", 0x1.0eb8c77dd64d6p-3, 0x1.78b61ae2a0e06p-3, 0x1.f747bce3265b8p+1),
       test::fork("f5", -0x1.cff3ba0e96c5dp-3, -0x1.98dfc5962ddd2p-4, 0x1.8c6a11a8a2308p+2)});
  const test::ReferenceComparison c = test::ReferenceChecker().compare(scene);
  EXPECT_EQ(c.optimum_refused, "");
  EXPECT_GE(c.optimum.fastest.expected_seconds, c.reference.expected_seconds - 1e-6);
  EXPECT_NEAR(c.consolidate.time_s, c.optimum.fastest.expected_seconds, 1e-6);
}

// A trip whose bare pull's corridor holds the fork it stacks later waits for a stack it takes,
// so it can never go; as the end of an interleaved pair its wait was dropped with the pair's own
// stacks, and findOptimum's plan of the fewest trips pulled a cup through the fork (found by
// optimum_scan on 5 of 1000 six-item tables, seed 1, within 0.26 m).
TEST(PlanValidity, NoTripWaitsForAStackItTakes) {
  const TableState scene = test::loose(
      {test::cup("c0", 0x1.396f1115eb432p-7, -0x1.1a5beed5ddad4p-4),
       test::cup("c1", -0x1.24185d647042dp-3, 0x1.e4ea03a4d898ep-4),
       test::cup("c2", 0x1.caca21a243bc1p-3, -0x1.b60b5c66ddac8p-5),
       test::fork("f3", 0x1.91e63e6d43398p-4, -0x1.a9be5534958c3p-8, 0x1.86e4b8546a225p+1),
       test::fork("f4", 0x1.d1a81f9f1401bp-3, 0x1.531c2044d41afp-4, 0x1.56dd0f88ff126p+1),
       test::fork("f5", -0x1.43abe94b537c4p-9, 0x1.d40f8a8fb8597p-6, 0x1.062a8d5462622p+2)});
  const Optimum optimum = findOptimum(scene, model(), test::simpleCost(false));
  EXPECT_EQ(test::firstRefusedStep(scene, optimum.fewest_trips), "");
  EXPECT_EQ(test::firstRefusedStep(scene, optimum.fastest), "");
  EXPECT_EQ(optimum.fewest_trips.trips, 2);
  CandidateOptions options;
  options.build_partners = static_cast<int>(kMaxPlannedStacks);
  options.chain_pulls = true;
  for (const TripCandidate& c : tripCandidates(scene, model(), test::simpleCost(false), options))
    EXPECT_EQ(c.blocked_by & c.takes, 0u) << describe(c.actions.front());
}

// The same on the evaluation's tables, larger than the exhaustive search solves, with both time
// models: every step of findOptimum's two plans and of consolidate's first plan is allowed.
TEST(PlanValidity, EveryStepOfThePlansOnTheTierTablesIsAllowed) {
  int steps = 0;
  for (const Tier tier : {Tier::Cups0, Tier::Utensils0, Tier::One, Tier::Two}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const TableState scene = generateScene(tier, seed);
      for (const ActionCost* cost : {static_cast<const ActionCost*>(&test::simpleCost(false)),
                                     static_cast<const ActionCost*>(&test::kinematicCost(false))}) {
        const std::string where =
            "tier " + std::string(toString(tier)) + ", seed " + std::to_string(seed);
        const Optimum optimum = findOptimum(scene, model(), *cost);
        const Plan plan = planClearing(scene, model(), *cost);
        for (const Plan* p : {&optimum.fastest, &optimum.fewest_trips, &plan}) {
          EXPECT_EQ(test::firstRefusedStep(scene, *p), "") << where;
          steps += static_cast<int>(p->steps.size());
        }
      }
    }
  }
  EXPECT_GT(steps, 0);
}

}  // namespace
}  // namespace busboy
