// Trips with two bare actions before the grasp, which the planner's candidates lack
// (planning/trip_candidates.h): the tests' exhaustive search finds them on tables of a bowl and
// four forks, and how much findOptimum and consolidate lose there is held to a bound.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "common/rng.h"
#include "exhaustive_reference.h"
#include "planning/clearing_planner.h"
#include "planning/consolidate_policy.h"
#include "planning/nominal_outcome.h"
#include "planning_costs.h"
#include "sim/episode.h"
#include "sim/outcome_simulator.h"

namespace busboy {
namespace {

using test::model;

// The reference's bound per stack for the simple time model.
double simpleBound() { return test::minSecondsPerStack(test::simpleTime().parameters()); }

// A bowl and four forks at random places (within 0.24 m of the table's centre) and angles,
// `count` tables that have no overlap.
std::vector<TableState> bowlAndFourForks(std::uint64_t seed, std::size_t count) {
  Rng rng(seed);
  const double turn = 2.0 * std::numbers::pi;
  std::vector<TableState> tables;
  while (tables.size() < count) {
    std::vector<Item> items;
    for (int k = 0; k < 5; ++k) {
      // One draw per statement: the operands of one expression are drawn in no fixed order.
      const double r = rng.uniform(0.0, 0.24);
      const Vec2 at = r * direction(rng.uniform(0.0, turn));
      const double theta = rng.uniform(0.0, turn);
      items.push_back(k == 0 ? test::bowl("bowl-1", at.x, at.y)
                             : test::fork("fork-" + std::to_string(k), at.x, at.y, theta));
    }
    TableState table = test::loose(std::move(items));
    if (!findOverlap(table, model().cell.tableware)) tables.push_back(std::move(table));
  }
  return tables;
}

// The longest run of bare actions in a plan.
int longestBareRun(const std::vector<Action>& actions) {
  int run = 0;
  int longest = 0;
  for (const Action& a : actions) {
    run = finalGrasp(a) ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  return longest;
}

// One of those tables: the least time stacks one fork onto another, a third onto those two,
// and the three onto the fourth, and grasps them with the bowl, whose grasp height the stack of
// four has risen to: five items in one trip of three actions (findOptimum's best is 0.6%
// slower).
TEST(BareChains, TheReferenceFindsATripOfTwoBareStacksAndAStackGrasp) {
  const TableState scene = test::loose(
      {test::bowl("bowl-1", 0x1.15d1a8c2a338dp-5, -0x1.25d8b9dc18971p-3),
       test::fork("fork-1", -0x1.4b89faf624b94p-3, 0x1.420e29dc517a2p-4, 0x1.5a924222ff849p+1),
       test::fork("fork-2", -0x1.2042e5989bb78p-4, 0x1.5f4a2d049ee6bp-4, 0x1.2776ef4ac0464p+1),
       test::fork("fork-3", 0x1.c1021cd57d774p-5, 0x1.0ab790831eee1p-3, 0x1.3ea1b41a175a4p+2),
       test::fork("fork-4", 0x1.2746e83ea1767p-8, -0x1.39d4cbdce737ep-6, 0x1.64fa85b44c10dp+1)});
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  ASSERT_EQ(reference.actions.size(), 3u);
  EXPECT_EQ(reference.trips, 1);
  EXPECT_TRUE(std::holds_alternative<StackMove>(reference.actions[0]));
  EXPECT_TRUE(std::holds_alternative<StackMove>(reference.actions[1]));
  ASSERT_TRUE(std::holds_alternative<StackGrasp>(reference.actions[2]));
  TableState at = scene;
  for (std::size_t a = 0; a < 2; ++a) at = applyNominal(at, reference.actions[a]);
  EXPECT_EQ(whatTheGraspTakes(at, reference.actions[2]).lifted.size(), 5u);
}

// On 80 such tables, noise off: the reference is never above findOptimum nor above a run of
// consolidate (it is the least time). How far above it they come where it needs those trips is
// held to 1%: findOptimum lacks them, and consolidate, which replans after each bare stack,
// chains two where its plan after the first shows the second.
TEST(BareChains, WhatTheTripsOfThreeActionsAreWorthOnABowlAndFourForks) {
  const ActionCost& cost = test::simpleCost(false);
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  const ConsolidatePolicy consolidate(model(), cost);
  int chained = 0;
  int optimum_above = 0;
  int consolidate_below_optimum = 0;
  double worst_optimum = 0.0;
  double worst_consolidate = 0.0;
  double most_below_optimum = 0.0;
  const std::vector<TableState> tables = bowlAndFourForks(31, 80);
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const test::ReferenceOptimum reference =
        test::exhaustiveOptimum(tables[k], model(), cost, simpleBound());
    const double best = reference.expected_seconds;
    const double optimum = findOptimum(tables[k], model(), cost).fastest.expected_seconds;
    EpisodeOptions options;
    options.record_actions = false;
    const double run =
        runEpisode(tables[k], consolidate, simulator, test::simpleTime(), 1, options).time_s;
    EXPECT_GE(optimum, best - 1e-6) << "table " << k;
    EXPECT_LE(optimum, 1.01 * best) << "table " << k;
    EXPECT_GE(run, best - 1e-6) << "table " << k;
    EXPECT_LE(run, 1.01 * best) << "table " << k;
    chained += longestBareRun(reference.actions) >= 2 ? 1 : 0;
    optimum_above += optimum > best + 1e-6 ? 1 : 0;
    consolidate_below_optimum += run < optimum - 1e-6 ? 1 : 0;
    worst_optimum = std::max(worst_optimum, optimum / best - 1.0);
    worst_consolidate = std::max(worst_consolidate, run / best - 1.0);
    most_below_optimum = std::max(most_below_optimum, 1.0 - run / optimum);
  }
  std::cout << tables.size() << " tables: " << chained
            << " with two bare actions in a row in the least-time plan; findOptimum above it on "
            << optimum_above << " (worst " << 100.0 * worst_optimum << "%), consolidate below "
            << "findOptimum on " << consolidate_below_optimum << " (by up to "
            << 100.0 * most_below_optimum << "%), above the least time by at most "
            << 100.0 * worst_consolidate << "%\n";
}

}  // namespace
}  // namespace busboy
