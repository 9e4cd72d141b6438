// The exact optimum against brute force on tiny scenes, the anytime planner's bound on large
// ones, and the time model behind the planner's cost interface.
#include "planning/clearing_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "exhaustive_reference.h"
#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning_costs.h"
#include "scenario/banquet.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using test::model;
using ::testing::HasSubstr;

// Every action that ends in a grasp, straight from the rules, with every rim angle of `angles`
// for every dish grasp and pick: the brute force's moves.
std::vector<Action> everyTrip(const TableState& s, int angles) {
  std::vector<Action> out;
  const std::size_t n = s.stacks().size();
  const auto angle = [&](int a) { return 2.0 * std::numbers::pi * a / angles; };
  const auto whole = [&](const TableState& t, std::size_t k) {
    return ItemLocation{
        k, lowestGraspableLevel(t.stack(k), model().cell.tableware, model().cell.gripper)};
  };
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < angles; ++a)
      out.push_back(makeSingleGrasp(s, whole(s, k), angle(a), model()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      if (i < j && checkMultiGrasp(s, {i, 0}, {j, 0}, model()))
        out.push_back(makeMultiGrasp(s, {i, 0}, {j, 0}, model()));
      if (const Result<Pull> pull = planPull(s, i, j, model())) {
        const TableState after = applyNominal(s, Action{*pull.value});
        out.push_back(PullGrasp{
            *pull.value, makeMultiGrasp(after, requireLocation(after, pull.value->moved),
                                        requireLocation(after, pull.value->toward), model())});
      }
      for (int p = 0; p < angles; ++p) {
        const Result<StackMove> move = planStack(s, {i, 0}, j, angle(p), model());
        if (!move) continue;
        const TableState after = applyNominal(s, Action{*move.value});
        const ItemLocation result{requireLocation(after, move.value->moved).stack, 0};
        for (int g = 0; g < angles; ++g) {
          out.push_back(StackGrasp{*move.value, makeSingleGrasp(after, result, angle(g), model())});
        }
        for (std::size_t k = 0; k < after.stacks().size(); ++k) {
          if (k != result.stack && checkMultiGrasp(after, result, {k, 0}, model())) {
            out.push_back(StackGrasp{*move.value, makeMultiGrasp(after, result, {k, 0}, model())});
          }
        }
      }
    }
  }
  return out;
}

// Least (trip weight * trips + expected seconds) over every sequence of trips, memoised on the
// state.
double bruteForce(const TableState& s, const ActionCost& cost, int angles, double trip_weight,
                  std::map<std::string, double>& memo) {
  if (s.empty()) return 0.0;
  const std::string k = test::stateKey(s);
  if (const auto it = memo.find(k); it != memo.end()) return it->second;
  double best = std::numeric_limits<double>::infinity();
  for (const Action& a : everyTrip(s, angles)) {
    EXPECT_TRUE(isAllowed(a, s, model()).ok()) << describe(a);
    const double c = (finalGrasp(a) ? trip_weight : 0.0) + cost.estimate(a, s)->expected_seconds;
    best = std::min(best, c + bruteForce(applyNominal(s, a), cost, angles, trip_weight, memo));
  }
  return memo[k] = best;
}

// 2 to 4 items on a small table, so that pulls, multi-object grasps and stacks all occur.
std::vector<TableState> tinyScenes() {
  CellParameters cell = defaultCell();
  cell.table = TableSize{0.42, 0.36};
  std::vector<TableState> scenes;
  const std::vector<TierSpec> specs{{1, 1, 0, 0, 1}, {0, 2, 1, 0, 1}, {2, 1, 0, 1, 2},
                                    {1, 2, 1, 1, 3}, {0, 1, 3, 0, 1}, {2, 2, 0, 0, 1}};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const TierSpec& spec : specs)
      scenes.push_back(generateScene(spec, mixSeed(seed, scenes.size()), cell));
  }
  return scenes;
}

TEST(ClearingOptimum, AgreesWithBruteForceOnTinyScenes) {
  int combined = 0;
  for (const bool noise : {false, true}) {
    // The simple time model does not depend on rim angles, so one angle is the whole search.
    const ActionCost& cost = test::simpleCost(noise);
    for (const TableState& scene : tinyScenes()) {
      std::map<std::string, double> fastest_memo;
      std::map<std::string, double> fewest_memo;
      const double fastest = bruteForce(scene, cost, 1, 0.0, fastest_memo);
      const double fewest = bruteForce(scene, cost, 1, 1e6, fewest_memo);
      PlannerOptions options;
      options.candidates.rim_angles = 1;
      options.candidates.build_stacks = false;  // trips of one action, as the brute force's
      const Optimum optimum = findOptimum(scene, model(), cost, options);
      EXPECT_NEAR(optimum.fastest.expected_seconds, fastest, 1e-6);
      EXPECT_EQ(optimum.fewest_trips.trips, static_cast<int>(std::floor(fewest / 1e6 + 0.5)));
      EXPECT_NEAR(optimum.fewest_trips.expected_seconds, std::fmod(fewest, 1e6), 1e-6);
      EXPECT_TRUE(optimum.fastest.exact);
      EXPECT_LE(optimum.fewest_trips.trips, optimum.fastest.trips);
      combined += optimum.fastest.trips < static_cast<int>(scene.stacks().size()) ? 1 : 0;
    }
  }
  EXPECT_GT(combined, 10) << "the tiny scenes should exercise combined trips";
}

// With the kinematic model the rim angle matters; the planner picks one per stack for combined
// trips, which a brute force over every pair of angles may only beat by little.
TEST(ClearingOptimum, IsCloseToBruteForceOverEveryRimAngleWithTheKinematicModel) {
  const ActionCost& cost = test::kinematicCost(false);
  for (std::size_t i = 0; i < 8; ++i) {
    const TableState scene = tinyScenes()[i];
    std::map<std::string, double> memo;
    const double brute = bruteForce(scene, cost, 4, 0.0, memo);
    PlannerOptions options;
    options.candidates.rim_angles = 4;
    options.candidates.build_stacks = false;
    const Plan plan = planClearing(scene, model(), cost, options);
    EXPECT_GE(plan.expected_seconds, brute - 1e-6);
    EXPECT_LE(plan.expected_seconds, 1.02 * brute) << "scene " << i;
  }
}

// Trips of two actions: never worse than trips of one action, never better than the exhaustive
// search over every action sequence (exhaustive_reference.h).
TEST(ClearingOptimum, BuiltStacksLieBetweenOneActionTripsAndEveryActionSequence) {
  int better = 0;
  for (const bool fewest_trips : {false, true}) {
    const double weight = fewest_trips ? 1e6 : 0.0;
    for (const TableState& scene : tinyScenes()) {
      const double everything =
          test::exhaustiveOptimum(scene, model(), test::simpleCost(false),
                                  test::minSecondsPerStack(test::simpleTime().parameters()), weight)
              .value;
      PlannerOptions options;
      options.candidates.rim_angles = 1;
      options.candidates.build_only_when_cheaper = false;
      options.objective = fewest_trips ? PlanObjective::FewestTrips : PlanObjective::ExpectedTime;
      const Plan built = planClearing(scene, model(), test::simpleCost(false), options);
      options.candidates.build_stacks = false;
      const Plan trips = planClearing(scene, model(), test::simpleCost(false), options);
      const auto value = [&](const Plan& p) { return weight * p.trips + p.expected_seconds; };
      EXPECT_LE(value(built), value(trips) + 1e-6);
      EXPECT_GE(value(built), everything - 1e-6);
      better += value(built) < value(trips) - 1e-6 ? 1 : 0;
    }
  }
  EXPECT_GT(better, 0) << "building stacks should pay somewhere";
}

TEST(ClearingOptimum, AnytimePlanIsNoBetterThanTheExactOneAndItsBoundNoWorse) {
  const ActionCost& cost = test::kinematicCost(false);
  // Whole stacks only, as candidatesFor gives the anytime search (no part grasps).
  CandidateOptions whole_stacks;
  whole_stacks.part_grasps = false;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const TableState scene = generateScene(Tier::Two, seed);
    const std::vector<TripCandidate> candidates =
        tripCandidates(scene, model(), cost, whole_stacks);
    const Plan exact = planFromCandidates(scene, candidates, {});
    PlannerOptions anytime_options;
    anytime_options.exact_stack_limit = 2;
    anytime_options.window_stacks = 6;
    const Plan anytime = planFromCandidates(scene, candidates, anytime_options);
    EXPECT_EQ(anytime.method, "anytime");
    EXPECT_FALSE(anytime.exact);
    EXPECT_GE(anytime.expected_seconds, exact.expected_seconds - 1e-9);
    EXPECT_LE(anytime.lower_bound_seconds, exact.expected_seconds + 1e-9);
    EXPECT_LE(anytime.expected_seconds, 1.1 * exact.expected_seconds) << "seed " << seed;
    EXPECT_GE(anytime.gapToBound(), 0.0);
  }
}

TEST(ClearingOptimum, PlansABanquetWithABoundOnItsGap) {
  const ActionCost& cost = test::simpleCost(true);
  const TableState scene = generateBanquet(5);
  const Plan plan = planClearing(scene, model(), cost);
  EXPECT_EQ(plan.method, "anytime");
  EXPECT_EQ(plan.items, 60);
  TableState state = scene;
  for (const PlanStep& step : plan.steps) {
    const Result<void> v = isAllowed(step.action, state, model());
    ASSERT_TRUE(v.ok()) << describe(step.action) << ": " << v.reason;
    state = applyNominal(state, step.action);
  }
  EXPECT_TRUE(state.empty());
  EXPECT_GT(plan.lower_bound_seconds, 0.0);
  EXPECT_LE(plan.lower_bound_seconds, plan.expected_seconds);
  EXPECT_LT(plan.gapToBound(), 0.5);
  EXPECT_GT(plan.objectsPerTrip(), 1.5);
}

// The trips of two actions that least_time_only leaves out are ones the least-time search
// leaves out anyway: the plans over the fewer candidates are the plans over all of them, exact
// on Tier 1 tables and anytime on a banquet.
TEST(ClearingOptimum, LeavingOutDominatedTripsEarlyChangesNoPlan) {
  struct Scene {
    TableState state;
    const ActionCost& cost;
  };
  std::vector<Scene> scenes;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    scenes.push_back({generateScene(Tier::One, seed), test::kinematicCost(true)});
  scenes.push_back({generateBanquet(3), test::simpleCost(true)});
  std::size_t all_count = 0;
  std::size_t fewer_count = 0;
  for (const Scene& scene : scenes) {
    CandidateOptions options;
    const std::vector<TripCandidate> all =
        tripCandidates(scene.state, model(), scene.cost, options);
    options.least_time_only = true;
    const std::vector<TripCandidate> fewer =
        tripCandidates(scene.state, model(), scene.cost, options);
    const Plan from_all = planFromCandidates(scene.state, all, {});
    const Plan from_fewer = planFromCandidates(scene.state, fewer, {});
    EXPECT_NEAR(from_fewer.expected_seconds, from_all.expected_seconds, 1e-9) << from_all.method;
    EXPECT_EQ(from_fewer.steps.size(), from_all.steps.size());
    EXPECT_EQ(from_fewer.method, from_all.method);
    EXPECT_LE(fewer.size(), all.size());
    all_count += all.size();
    fewer_count += fewer.size();
  }
  EXPECT_LT(fewer_count, all_count);  // and it does leave some out
  std::cout << "  " << fewer_count << " candidates of " << all_count << "\n";
}

TEST(ClearingOptimum, RefusesMoreStacksThanItCanCount) {
  std::vector<Item> cups;
  cups.reserve(65);
  for (int i = 0; i < 65; ++i) cups.push_back(test::cup("cup-" + std::to_string(i), 0.0, 0.0));
  try {
    (void)planClearing(test::loose(std::move(cups)), model(), test::simpleCost(false));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("at most 64 stacks, the table has 65"));
  }
}

TEST(ClearingOptimum, RefusesAnExactSearchTooLargeToStore) {
  PlannerOptions options;
  options.exact_stack_limit = 30;
  try {
    (void)planClearing(generateScene(Tier::One, 1), model(), test::simpleCost(false), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("exact_stack_limit must be 0 to 20"));
    EXPECT_THAT(e.what(), HasSubstr("got 30"));
  }
}

TEST(ClearingOptimum, AnEmptyTableHasAnEmptyPlan) {
  const Optimum o = findOptimum(TableState{}, model(), test::simpleCost(false));
  EXPECT_TRUE(o.fastest.steps.empty());
  EXPECT_EQ(o.fewest_trips.trips, 0);
  EXPECT_EQ(o.fastest.expected_seconds, 0.0);
}

// The time model behind the interface: noise off is the time model's seconds; noise on adds the
// recovery of what may fail, the grasp failure growing with the lip spread.
TEST(TimeModelCost, ChargesTheRecoveryOfLikelyFailures) {
  const TableState scene =
      test::stacks({{test::bowl("bowl-1", 0.1, 0.0), test::cup("cup-1", 0.1, 0.0)},
                    {test::bowl("bowl-2", -0.2, 0.1)}});
  const Action nested{makeSingleGrasp(scene, {0, 0}, 0.0, model())};
  const Action lone{makeSingleGrasp(scene, {1, 0}, 0.0, model())};
  const ActionEstimate off = *test::kinematicCost(false).estimate(nested, scene);
  EXPECT_DOUBLE_EQ(off.seconds, *test::kinematicTime().seconds(nested, scene));
  EXPECT_DOUBLE_EQ(off.expected_seconds, off.seconds);
  EXPECT_EQ(off.failure_probability, 0.0);
  const ActionEstimate on = *test::kinematicCost(true).estimate(nested, scene);
  const NoiseModel noise;
  const double spread =
      lipSpread(scene.stack(0), 0, model().cell.tableware) / model().rules.jaw_height;
  const double p = noise.grasp_failure_base +
                   noise.grasp_failure_spread * std::pow(spread, noise.grasp_failure_exponent);
  EXPECT_NEAR(on.failure_probability, p, 1e-12);
  EXPECT_NEAR(on.expected_seconds, on.seconds * (1.0 + p), 1e-9)
      << "the recovery is the same grasp again";
  EXPECT_LT(test::kinematicCost(true).estimate(lone, scene)->failure_probability, p);
  EXPECT_EQ(test::kinematicCost(true).name(), "kinematic");
  // A penalty per dropped unit: the drop share of the failures pays it on top.
  const TimeModelCost penalised(test::kinematicTime(), model(), noise, 30.0);
  EXPECT_NEAR(penalised.estimate(nested, scene)->expected_seconds,
              on.expected_seconds + p * noise.drop_share * 30.0, 1e-9);
  try {
    const TimeModelCost negative(test::kinematicTime(), model(), noise, -1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("drop penalty must not be negative"));
  }
}

}  // namespace
}  // namespace busboy
