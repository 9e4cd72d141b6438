// Trips with two bare actions before the grasp, the planner's chained trips
// (planning/trip_candidates.h): the tests' exhaustive search finds that they pay on tables of a
// bowl and four forks, and findOptimum and consolidate must find the same least time there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "exhaustive_reference.h"
#include "model/stack_geometry.h"
#include "planning/clearing_planner.h"
#include "planning/consolidate_policy.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning_costs.h"
#include "random_tables.h"
#include "reference_comparison.h"
#include "sim/episode.h"
#include "sim/outcome_simulator.h"

namespace busboy {
namespace {

using test::model;
using test::randomTables;

// The reference's bound per stack for the simple time model.
double simpleBound() { return test::minSecondsPerStack(test::simpleTime().parameters()); }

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

// On each of `tables`, noise off: findOptimum's plans are allowed step by step and it is the
// reference's least time, no run of consolidate beats it, and every run is within 0.5% of it;
// and at least `chained` of them are cleared fastest with two bare actions in a row.
void expectTheLeastTime(const std::string& what, const std::vector<TableState>& tables,
                        int chained) {
  const test::ReferenceChecker checker;
  int with_chains = 0;
  double worst_consolidate = 0.0;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const test::ReferenceComparison c = checker.compare(tables[k]);
    const test::ReferenceOptimum& reference = c.reference;
    const double best = reference.expected_seconds;
    const double optimum = c.optimum.fastest.expected_seconds;
    const double run = c.consolidate.time_s;
    EXPECT_EQ(c.optimum_refused, "") << what << ", table " << k;
    EXPECT_NEAR(optimum, best, 1e-6) << what << ", table " << k;
    EXPECT_GE(run, optimum - 1e-6) << what << ", table " << k;
    EXPECT_LE(run, 1.005 * best) << what << ", table " << k;
    with_chains += longestBareRun(reference.actions) >= 2 ? 1 : 0;
    worst_consolidate = std::max(worst_consolidate, run / best - 1.0);
  }
  EXPECT_GE(with_chains, chained) << what;
  std::cout << tables.size() << " tables of " << what << ": " << with_chains
            << " cleared fastest with two bare actions in a row; consolidate at most "
            << 100.0 * worst_consolidate << "% above the least time\n";
}

// One of those tables: the least time stacks one fork onto another, a third onto those two,
// and the three onto the fourth, and grasps them with the bowl, whose grasp height the stack of
// four has risen to: five items in one trip of three actions. Without chained trips
// findOptimum's best was 0.6% slower; now it is the same trip.
TEST(BareChains, TheReferenceAndFindOptimumTakeTheFiveItemsInOneTripOfThreeActions) {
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
  const Plan fastest = findOptimum(scene, model(), test::simpleCost(false)).fastest;
  EXPECT_NEAR(fastest.expected_seconds, reference.expected_seconds, 1e-6);
  EXPECT_EQ(fastest.trips, 1);
  ASSERT_EQ(fastest.steps.size(), 3u);
  EXPECT_EQ(fastest.steps[2].binned.size(), 5u);
  // Consolidate plans the same trip from the start.
  const Plan plan = planClearing(scene, model(), test::simpleCost(false));
  EXPECT_NEAR(plan.expected_seconds, reference.expected_seconds, 1e-6);
  EXPECT_EQ(plan.trips, 1);
}

// Chained trips are for tables the exact search solves: on a larger one a decision would spend
// most of its time on them (a banquet's), and the anytime search goes without.
TEST(BareChains, NoChainedTripsOnATableLargerThanTheExactSearchSolves) {
  PlannerOptions options;
  options.exact_stack_limit = 4;
  std::vector<Item> items;
  items.reserve(5);
  for (int k = 0; k < 5; ++k) items.push_back(test::cup("cup-" + std::to_string(k), 0.15 * k, 0));
  EXPECT_EQ(candidatesFor(test::loose(items), options).chain_partners, 0);
  items.pop_back();
  EXPECT_EQ(candidatesFor(test::loose(items), options).chain_partners,
            options.candidates.chain_partners);
  EXPECT_GT(options.candidates.chain_partners, 0);
}

// On 80 such tables: without chained trips findOptimum was above the least time on 23 of them,
// by up to 0.79%, and consolidate below findOptimum.
TEST(BareChains, FindOptimumAndConsolidateFindTheLeastTimeOnABowlAndFourForks) {
  expectTheLeastTime("a bowl and four forks", randomTables(31, 80, "bffff", 0.24), 20);
}

// A chain whose second bare action is a pull: a cup stacked into the bowl, the other cup pulled
// to it, then the fork stacked onto the first cup and grasped with the bowl and the pulled cup.
// With chains only from bare stacks cheaper than a trip, findOptimum lost on 16 of 583 such
// tables (within 0.26 m), by up to 0.8%.
TEST(BareChains, FindOptimumAndConsolidateFindTheLeastTimeOnABowlTwoCupsAndAFork) {
  expectTheLeastTime("a bowl, two cups and a fork", randomTables(5, 150, "bccf", 0.26), 3);
}

// An interleaved pair of trips (planning/trip_candidates.h): the cup c0 blocks the fork f2's
// pull toward f4, and the least time stacks c0 into the bowl b1, which clears the way,
// pull-grasps the two forks, and only then ends the bowl's trip with a pull-grasp of it and c3,
// which the forks were in the way of. Without such pairs findOptimum's best was 1.1% slower;
// now it is this plan, and consolidate makes it.
TEST(BareChains, ABareStackThatClearsAnotherTripsWayBeforeItsOwnTripEndsIsFound) {
  const TableState scene = test::loose(
      {test::cup("c0", -0x1.b80906139e9b2p-6, -0x1.16bbd197272bcp-3),
       test::bowl("b1", -0x1.0eae5fc93f5d2p-3, 0x1.642ca8853e59fp-4),
       test::fork("f2", -0x1.87e47b9786f5cp-4, -0x1.15221ac90f7bcp-3, 0x1.1d7ef450c212bp+2),
       test::cup("c3", 0x1.bad6800255fb4p-4, 0x1.0ab2002cf29aep-4),
       test::fork("f4", -0x1.4155161c2c504p-6, 0x1.0e061071ae23cp-7, 0x1.1f11a022b5ba1p+2)});
  const std::size_t f2 = requireLocation(scene, "f2").stack;
  const std::size_t f4 = requireLocation(scene, "f4").stack;
  EXPECT_FALSE(planPull(scene, f2, f4, model())) << "c0 should be in the fork's way";
  const Result<StackMove> clear = planStack(scene, requireLocation(scene, "c0"),
                                            requireLocation(scene, "b1").stack, 0.0, model());
  ASSERT_TRUE(clear);
  const TableState cleared = applyNominal(scene, Action{*clear.value});
  EXPECT_TRUE(planPull(cleared, requireLocation(cleared, "f2").stack,
                       requireLocation(cleared, "f4").stack, model()));
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  ASSERT_EQ(reference.actions.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<StackMove>(reference.actions[0]));
  EXPECT_TRUE(std::holds_alternative<PullGrasp>(reference.actions[1]));
  EXPECT_TRUE(std::holds_alternative<PullGrasp>(reference.actions[2]));
  const Plan fastest = findOptimum(scene, model(), test::simpleCost(false)).fastest;
  EXPECT_NEAR(fastest.expected_seconds, reference.expected_seconds, 1e-6);
  EXPECT_EQ(fastest.trips, 2);
  ASSERT_EQ(fastest.steps.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<StackMove>(fastest.steps[0].action));
  EXPECT_EQ(std::get<PullGrasp>(fastest.steps[1].action).pull.moved, "f2");
  // Consolidate plans it from the start, and its run, noise off, takes the least time.
  const Plan plan = planClearing(scene, model(), test::simpleCost(false));
  EXPECT_NEAR(plan.expected_seconds, reference.expected_seconds, 1e-6);
  EXPECT_EQ(plan.trips, 2);
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  const ConsolidatePolicy consolidate(model(), test::simpleCost(false));
  EpisodeOptions options;
  options.record_actions = false;
  const RunMetrics run = runEpisode(scene, consolidate, simulator, test::simpleTime(), 1, options);
  EXPECT_NEAR(run.time_s, reference.expected_seconds, 1e-6);
  EXPECT_EQ(run.trips, 2);
}

// findOptimum's `fastest` plan for `scene` takes the reference's time with steps the rules
// allow in order.
void expectFindOptimumTakesTheReferencesTime(const TableState& scene, const Plan& fastest,
                                             const test::ReferenceOptimum& reference) {
  EXPECT_NEAR(fastest.expected_seconds, reference.expected_seconds, 1e-6);
  EXPECT_EQ(test::firstRefusedStep(scene, fastest), "");
}

// That, and consolidate, noise off, neither beats it nor is more than 0.5% above it.
void expectTheReferencesTime(const TableState& scene, const test::ReferenceOptimum& reference) {
  const ActionCost& cost = test::simpleCost(false);
  const Plan fastest = findOptimum(scene, model(), cost).fastest;
  expectFindOptimumTakesTheReferencesTime(scene, fastest, reference);
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  const ConsolidatePolicy consolidate(model(), cost);
  EpisodeOptions options;
  options.record_actions = false;
  const double run =
      runEpisode(scene, consolidate, simulator, test::simpleTime(), 1, options).time_s;
  EXPECT_GE(run, fastest.expected_seconds - 1e-6);
  EXPECT_LE(run, 1.005 * reference.expected_seconds);
}

// The other interleaved pair: the fork f1 is pulled toward f3, f3 goes with f2 in a pull-grasp,
// and then f1 is pull-grasped with f4 from where it was pulled to (from where it lay, f2 was in
// that pull's way). The trip of f1's two pulls needs f3 on the table for its first: with no
// record of that, the search once planned f3's trip first, then a pull toward f3 gone, and came
// in below the reference; without the pair it was 0.80% above it.
TEST(BareChains, APullTowardAForkThatGoesBeforeThePullsOwnTripEnds) {
  const TableState scene = test::loose(
      {test::bowl("b0", 0x1.6f3f713aadcd5p-3, -0x1.02e25c825664fp-3),
       test::fork("f1", -0x1.72d4749c0d678p-6, 0x1.dd0d5e85fe529p-5, 0x1.8bbc0fd47a40dp-2),
       test::fork("f2", -0x1.717189c7dd355p-3, 0x1.24ec73fcde529p-3, 0x1.89e97cb55ec2p+0),
       test::fork("f3", -0x1.849fab19708ep-4, 0x1.a7e2e60b5b9edp-3, 0x1.22d33e385891ep+0),
       test::fork("f4", -0x1.e23f5e267a41cp-4, -0x1.1f49aa3d84127p-7, 0x1.8b30884056e7ep+1)});
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  ASSERT_EQ(reference.actions.size(), 4u);
  ASSERT_TRUE(std::holds_alternative<Pull>(reference.actions[0]));
  EXPECT_EQ(std::get<Pull>(reference.actions[0]).moved, "f1");
  expectTheReferencesTime(scene, reference);
}

// A chain that starts with a bare stack dearer than a trip of what it moves: c1 stacked into the
// bowl b0 costs more than c1's own trip, but it raises b0's grasp height into the multi-object
// window of c2's, and then one trip takes all four: f3 stacked into c2, and a pull-grasp of the
// two units. Consolidate leaves out the chains of such dear stacks but where one opens a window
// like this; before it made this exception it cleared the table 0.62% slower.
TEST(BareChains, ADearBareStackThatOpensAGraspWindowStartsConsolidatesChain) {
  const TableState scene = test::loose(
      {test::bowl("b0", 0x1.1125adff6c5ebp-3, 0x1.9c4bad91d3511p-3),
       test::cup("c1", 0x1.ffd603aa35f71p-3, -0x1.7ea69f141f5afp-5),
       test::cup("c2", -0x1.b12f2a44f9d18p-4, 0x1.1c01815899015p-5),
       test::fork("f3", -0x1.f8e8fb9500c43p-7, -0x1.c9a115bf986f5p-3, 0x1.9d3d514371b8bp-2)});
  const ActionCost& cost = test::simpleCost(false);
  const auto& cell = model().cell;
  const auto height = [&](const Stack& s) {
    return graspHeight(s, 0, cell.tableware, cell.gripper);
  };
  const std::size_t b0 = requireLocation(scene, "b0").stack;
  const std::size_t c1 = requireLocation(scene, "c1").stack;
  const std::size_t c2 = requireLocation(scene, "c2").stack;
  const double window = model().rules.multi_grasp_height_threshold;
  EXPECT_GT(std::abs(height(scene.stack(b0)) - height(scene.stack(c2))), window);
  EXPECT_LE(std::abs(height(stackedResult(scene, {c1, 0}, b0)) - height(scene.stack(c2))), window);
  // Dear at every rim angle the planner tries.
  double least_stack = INFINITY;
  double least_trip = INFINITY;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::numbers::pi / 4.0;
    const Result<StackMove> stack = planStack(scene, {c1, 0}, b0, angle, model());
    if (stack) {
      const Result<ActionEstimate> e = cost.estimate(Action{*stack.value}, scene);
      if (e) least_stack = std::min(least_stack, e->expected_seconds);
    }
    const Result<ActionEstimate> trip =
        cost.estimate(Action{makeSingleGrasp(scene, {c1, 0}, angle, model())}, scene);
    if (trip) least_trip = std::min(least_trip, trip->expected_seconds);
  }
  ASSERT_TRUE(std::isfinite(least_stack) && std::isfinite(least_trip));
  EXPECT_GE(least_stack, least_trip);

  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), cost, simpleBound());
  EXPECT_EQ(reference.trips, 1);
  EXPECT_EQ(longestBareRun(reference.actions), 2);
  EXPECT_NEAR(findOptimum(scene, model(), cost).fastest.expected_seconds,
              reference.expected_seconds, 1e-6);
  const Plan plan = planClearing(scene, model(), cost);
  EXPECT_NEAR(plan.expected_seconds, reference.expected_seconds, 1e-6);
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  const ConsolidatePolicy consolidate(model(), cost);
  EpisodeOptions options;
  options.record_actions = false;
  const RunMetrics run = runEpisode(scene, consolidate, simulator, test::simpleTime(), 1, options);
  EXPECT_NEAR(run.time_s, reference.expected_seconds, 1e-6);
  EXPECT_EQ(run.trips, 1);
}

// A bowl pulled toward another, which is then stacked into it where it now stands beside the
// cup, and the two bowls grasped with the cup: a stack-grasp after a bare pull of the two it
// stacks (found on 2 of 5391 random tables of two bowls, a cup and a fork within 0.30 m, where
// findOptimum was up to 0.43% above the least time without it).
TEST(BareChains, APulledBowlIsStackedOntoWhereItNowStandsAndGraspedWithACup) {
  const TableState scene = test::loose(
      {test::bowl("b0", 0x1.b1eebb170d4bfp-3, 0x1.5c8964c387271p-4),
       test::bowl("b1", -0x1.5dfa1abd607d2p-5, -0x1.29dc2b06b53dep-2),
       test::cup("c2", 0x1.b2b818c2dc1b7p-4, -0x1.1f365a9f807f8p-2),
       test::fork("f3", -0x1.ffa7e34ef003ep-5, -0x1.69754287d5acep-4, 0x1.4f40969d435bep+1)});
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  ASSERT_EQ(reference.actions.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<Pull>(reference.actions[1]));
  EXPECT_EQ(std::get<Pull>(reference.actions[1]).moved, "b0");
  ASSERT_TRUE(std::holds_alternative<StackGrasp>(reference.actions[2]));
  EXPECT_EQ(std::get<StackGrasp>(reference.actions[2]).stack.moved, "b1");
  expectTheReferencesTime(scene, reference);
}

// The same pull, then the stack of the other bowl into the pulled one, then the fork stacked
// onto those and grasped with the cup: one trip of four actions from a bare pull, a chain that
// starts with a pull (CandidateOptions::chain_pulls). On 2 of 7321 random tables within 0.34 m
// findOptimum was up to 0.37% above the least time without it, and consolidate, which found it
// by replanning after the pull, came in below findOptimum.
TEST(BareChains, APullThenTheOtherBowlStackedIntoItThenAStackGraspIsOneTrip) {
  const TableState scene = test::loose(
      {test::bowl("b0", -0x1.63245b2a359e6p-3, 0x1.98a23f02af4cp-4),
       test::bowl("b1", 0x1.f97c047cd73dp-4, -0x1.f86b01bc94063p-3),
       test::cup("c2", -0x1.e4c17e8f89885p-5, -0x1.0bbc67792043p-2),
       test::fork("f3", 0x1.b68e2e9054006p-4, 0x1.6a3437e1ab202p-5, 0x1.486692edddb3p+2)});
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  EXPECT_EQ(reference.trips, 1);
  ASSERT_EQ(reference.actions.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<Pull>(reference.actions[0]));
  ASSERT_TRUE(std::holds_alternative<StackMove>(reference.actions[1]));
  EXPECT_EQ(std::get<StackMove>(reference.actions[1]).moved, "b1");
  expectTheReferencesTime(scene, reference);
}

// Wider tables of two bowls, a cup and a fork, where those two patterns were found.
TEST(BareChains, FindOptimumAndConsolidateFindTheLeastTimeOnTwoBowlsACupAndAFork) {
  expectTheLeastTime("two bowls, a cup and a fork", randomTables(34, 150, "bbcf", 0.34), 10);
}

// A bowl pulled toward another, then a trip of that other with a third bowl, then a fork stacked
// onto another and a third onto those, grasped with the pulled bowl where it now stands: the
// stack-grasp after a bare pull takes neither stack of the pull
// (CandidateOptions::stacks_beside_pull). Found on 2 of 1000 random tables of three bowls and
// three forks within 0.34 m, where findOptimum was up to 1.5% above the least time without it.
// Consolidate, with the restrictions of its own, is still 1.5% above the least time here.
TEST(BareChains, AForkStackIsGraspedWithAPulledBowlAfterATripOfTheBowlItWasPulledToward) {
  const TableState scene = test::loose(
      {test::bowl("b0", -0x1.48ee740451a27p-2, -0x1.660405ae98b1fp-5),
       test::bowl("b1", -0x1.6f2dfd6beb811p-7, -0x1.1c6601351a469p-8),
       test::bowl("b2", 0x1.e37cf8dfe2a4fp-3, 0x1.2853763d2d963p-6),
       test::fork("f3", -0x1.13107b3bc33ecp-3, 0x1.c702688945771p-4, 0x1.6759749566b64p+1),
       test::fork("f4", -0x1.cdac9b5983809p-3, 0x1.bec6972614213p-3, 0x1.0b636a1cc714ap+2),
       test::fork("f5", -0x1.309e1ce3ebb1dp-3, -0x1.3871df2d0d1e1p-2, 0x1.4dc3f20200aafp+1)});
  const test::ReferenceOptimum reference =
      test::exhaustiveOptimum(scene, model(), test::simpleCost(false), simpleBound());
  EXPECT_EQ(reference.trips, 2);
  ASSERT_TRUE(std::holds_alternative<Pull>(reference.actions.front()));
  EXPECT_EQ(std::get<Pull>(reference.actions.front()).moved, "b0");
  const auto* last = std::get_if<StackGrasp>(&reference.actions.back());
  ASSERT_NE(last, nullptr);
  EXPECT_NE(std::find(last->grasp.targets.begin(), last->grasp.targets.end(), "b0"),
            last->grasp.targets.end());
  expectFindOptimumTakesTheReferencesTime(
      scene, findOptimum(scene, model(), test::simpleCost(false)).fastest, reference);
  EXPECT_GE(planClearing(scene, model(), test::simpleCost(false)).expected_seconds,
            reference.expected_seconds - 1e-6);
}

}  // namespace
}  // namespace busboy
