// The consolidate policy: allowed decisions, every tier cleared through the episode runner, the
// known best plan on hand-made scenes, and the whole plan exposed for the console.
#include "planning/consolidate_policy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "planning/nominal_outcome.h"
#include "planning/policies.h"
#include "planning/rules.h"
#include "planning_costs.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/evaluation.h"
#include "sim/outcome_simulator.h"
#include "sim/report.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::kinematicCost;
using test::model;
using ::testing::HasSubstr;

TEST(ConsolidatePolicy, IsRegisteredAndRefusesAnEmptyTable) {
  const auto policy = makePolicy("consolidate", model(), &kinematicCost(false));
  EXPECT_EQ(policy->name(), "consolidate");
  EXPECT_EQ(policyNames().back(), "consolidate");
  Rng rng(1);
  try {
    (void)policy->decide(TableState{}, rng);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("needs a table with items"));
  }
  // Without a cost it still plans (fewest trips) and decides.
  const TableState scene = generateScene(Tier::One, 3);
  const Decision d = makePolicy("consolidate")->decide(scene, rng);
  EXPECT_TRUE(isAllowed(d.action, scene, model()).ok()) << describe(d.action);
}

// Noise on (missed stacks, short pulls, slips leave odd states): never a forbidden action.
TEST(ConsolidatePolicy, NeverProposesAForbiddenAction) {
  const ConsolidatePolicy policy(model(), kinematicCost(true));
  const OutcomeSimulator sim(model(), NoiseModel{});
  int decisions = 0;
  for (const Tier tier : allTiers()) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      TableState state = generateScene(tier, seed);
      Rng rng(seed);
      Rng outcome_rng(mixSeed(seed, "outcome"));
      for (int step = 0; step < 40 && !state.empty(); ++step) {
        const Decision d = policy.decide(state, rng);
        const Result<void> v = isAllowed(d.action, state, model());
        ASSERT_TRUE(v.ok()) << toString(tier) << " seed " << seed << ": " << describe(d.action)
                            << ": " << v.reason;
        EXPECT_THAT(d.reason, HasSubstr("consolidate: "));
        const std::size_t stacks_before = state.stacks().size();
        const StepOutcome out = sim.apply(state, d.action, outcome_rng);
        if (!finalGrasp(d.action)) {
          ASSERT_TRUE(std::holds_alternative<StackMove>(d.action)) << describe(d.action);
          EXPECT_LE(out.state.stacks().size(), stacks_before)
              << "a bare stack builds, unless it misses";
        }
        state = out.state;
        ++decisions;
      }
      EXPECT_TRUE(state.empty()) << toString(tier) << " seed " << seed;
    }
  }
  EXPECT_GT(decisions, 100);
}

// Through the episode runner, which checks every decision against the rules.
void clearEveryTier(bool noise, bool far_bin) {
  const TimeModel& time =
      far_bin ? static_cast<const TimeModel&>(test::farBinTime()) : test::kinematicTime();
  const TimeModelCost cost(time, model(), noise ? NoiseModel{} : NoiseModel::off());
  const ConsolidatePolicy policy(model(), cost);
  const OutcomeSimulator sim(model(), noise ? NoiseModel{} : NoiseModel::off());
  for (const Tier tier : allTiers()) {
    for (std::uint64_t seed = 11; seed <= 14; ++seed) {
      const TableState scene = generateScene(tier, seed);
      const RunMetrics r = runEpisode(scene, policy, sim, time, seed);
      const std::string what = std::string(toString(tier)) + " seed " + std::to_string(seed) +
                               (noise ? " noise on" : " noise off") +
                               (far_bin ? ", bin 5 s away" : "");
      EXPECT_EQ(r.left_on_table, 0) << what;
      EXPECT_LE(r.trips, r.actions) << what;
      if (noise) continue;
      EXPECT_TRUE(r.cleared) << what;
      // As planned, or better: replanning after a built stack may build on it again.
      EXPECT_LE(r.time_s, policy.plan(scene)->expected_seconds + 1e-6) << what;
      if (!far_bin) {
        EXPECT_EQ(r.trips, r.actions) << what << ": near the bin no stack is worth its own action";
      }
    }
  }
}

TEST(ConsolidatePolicy, ClearsEveryTierThroughTheEpisodeRunner) {
  for (const bool noise : {false, true}) {
    for (const bool far_bin : {false, true}) clearEveryTier(noise, far_bin);
  }
}

Plan planOf(const TableState& scene) { return planClearing(scene, model(), kinematicCost(false)); }

TEST(ConsolidatePolicy, TwoBowlsSideBySideGoInOneMultiObjectGrasp) {
  const TableState scene = test::loose({bowl("bowl-1", 0.0, 0.0), bowl("bowl-2", 0.18, 0.0)});
  const Plan plan = planOf(scene);
  ASSERT_EQ(plan.steps.size(), 1U);
  const auto* grasp = std::get_if<Grasp>(&plan.steps[0].action);
  ASSERT_NE(grasp, nullptr) << describe(plan.steps[0].action);
  EXPECT_EQ(grasp->targets.size(), 2U);
  EXPECT_TRUE(plan.exact);
  EXPECT_EQ(plan.trips, 1);
  EXPECT_EQ(plan.items, 2);
}

TEST(ConsolidatePolicy, ACupFarFromABowlIsStackedIntoIt) {
  const TableState scene = test::loose({cup("cup-1", -0.25, 0.15), bowl("bowl-1", 0.2, -0.1)});
  const Plan plan = planOf(scene);
  ASSERT_EQ(plan.steps.size(), 1U);
  const auto* sg = std::get_if<StackGrasp>(&plan.steps[0].action);
  ASSERT_NE(sg, nullptr) << describe(plan.steps[0].action);
  EXPECT_EQ(sg->stack.moved, "cup-1");
  EXPECT_EQ(sg->stack.onto, "bowl-1");
}

// A fork into one of two bowls side by side, and a grasp of both: three items in one trip.
TEST(ConsolidatePolicy, AForkIntoABowlBesideAnotherTakesAllThreeAtOnce) {
  const TableState scene = test::loose(
      {bowl("bowl-1", 0.0, 0.0), bowl("bowl-2", 0.18, 0.0), fork("fork-1", -0.25, 0.18, 0.0)});
  const Plan plan = planOf(scene);
  ASSERT_EQ(plan.steps.size(), 1U) << describe(plan.steps[0].action);
  const auto* sg = std::get_if<StackGrasp>(&plan.steps[0].action);
  ASSERT_NE(sg, nullptr) << describe(plan.steps[0].action);
  EXPECT_EQ(sg->stack.moved, "fork-1");
  EXPECT_EQ(sg->grasp.targets.size(), 2U);
  EXPECT_EQ(plan.steps[0].binned.size(), 3U);
  EXPECT_DOUBLE_EQ(plan.objectsPerTrip(), 3.0);
}

// With the bin 5 s away a trip costs about 20 s and a bare stack 12.5 s: the cup goes into the
// bowl first, then the fork onto the cup and the whole stack to the bin, one trip for three.
TEST(ConsolidatePolicy, BuildsAStackOverTwoActionsWhenTheBinIsFar) {
  const TableState scene = test::loose(
      {bowl("bowl-1", 0.15, 0.0), cup("cup-1", -0.25, 0.15), fork("fork-1", -0.2, -0.2, 0.5)});
  const Plan near = planOf(scene);
  EXPECT_EQ(near.trips, static_cast<int>(near.steps.size())) << "near the bin every step is a trip";
  const Plan far = planClearing(scene, model(), test::farBinCost());
  ASSERT_EQ(far.steps.size(), 2U);
  EXPECT_EQ(far.trips, 1);
  const auto* build = std::get_if<StackMove>(&far.steps[0].action);
  ASSERT_NE(build, nullptr) << describe(far.steps[0].action);
  EXPECT_TRUE(far.steps[0].binned.empty());
  const auto* finish = std::get_if<StackGrasp>(&far.steps[1].action);
  ASSERT_NE(finish, nullptr) << describe(far.steps[1].action);
  EXPECT_EQ(far.steps[1].binned.size(), 3U);
  EXPECT_DOUBLE_EQ(far.objectsPerTrip(), 3.0);
  Rng rng(1);
  const Decision d = ConsolidatePolicy(model(), test::farBinCost()).decide(scene, rng);
  EXPECT_EQ(d.action, far.steps[0].action);
  EXPECT_THAT(d.reason, HasSubstr("stack to build a unit a later trip takes"));
}

// The plan the console shows: its first step is the decision, and executed step by step in the
// nominal outcome every step is allowed and the totals add up.
void expectTheWholePlanExposed(const ActionCost& cost, bool builds_expected) {
  const ConsolidatePolicy policy(model(), cost);
  int built = 0;
  for (const Tier tier : {Tier::One, Tier::Two}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const TableState scene = generateScene(tier, seed);
      const Plan plan = *policy.plan(scene);
      Rng rng(seed);
      EXPECT_EQ(policy.decide(scene, rng).action, plan.steps.at(0).action);
      TableState state = scene;
      double seconds = 0.0;
      int items = 0;
      for (const PlanStep& step : plan.steps) {
        const Result<void> v = isAllowed(step.action, state, model());
        ASSERT_TRUE(v.ok()) << describe(step.action) << ": " << v.reason;
        EXPECT_EQ(whatTheGraspTakes(state, step.action).lifted, step.binned);
        EXPECT_GE(step.estimate.expected_seconds, step.estimate.seconds);
        seconds += step.estimate.expected_seconds;
        items += static_cast<int>(step.binned.size());
        state = applyNominal(state, step.action);
      }
      EXPECT_TRUE(state.empty());
      EXPECT_NEAR(plan.expected_seconds, seconds, 1e-9);
      EXPECT_EQ(plan.items, items);
      EXPECT_LE(plan.trips, static_cast<int>(plan.steps.size()));
      built += static_cast<int>(plan.steps.size()) - plan.trips;
      EXPECT_TRUE(plan.exact);
      EXPECT_EQ(plan.gapToBound(), 0.0);
    }
  }
  if (builds_expected) {
    EXPECT_GT(built, 0) << "with the bin far away some plans build stacks";
  }
}

TEST(ConsolidatePolicy, ExposesTheWholeRemainingPlan) {
  expectTheWholePlanExposed(kinematicCost(true), false);
  expectTheWholePlanExposed(test::farBinCost(), true);
}

// busboy-eval's gap to the optimum: none for consolidate with noise off, some for Random.
TEST(ConsolidatePolicy, EvaluationReportsTheGapToTheOptimum) {
  EvaluationSettings settings;
  settings.policies = {"random", "consolidate"};
  settings.noise = NoiseModel::off();
  const std::vector<EvaluationRow> rows =
      evaluate({generateTierScenes(Tier::One, 3, 5)}, settings, model(), test::kinematicTime());
  ASSERT_EQ(rows.size(), 2U);
  for (const EvaluationRow& r : rows) {
    ASSERT_TRUE(r.optimal_time_s && r.optimal_trips && r.optimum_gap) << r.policy;
    EXPECT_LE(*r.optimal_trips, r.trips) << r.policy;
  }
  EXPECT_GT(*rows[0].optimum_gap, 0.2) << "random";
  EXPECT_NEAR(*rows[1].optimum_gap, 0.0, 1e-9) << "consolidate executes the optimum";
  EXPECT_THAT(markdownTable(rows), HasSubstr("| Opt. Time (s) | Opt. Gap | Opt. Trips |"));
  const nlohmann::json json = evaluationJson(nlohmann::json::object(), rows);
  EXPECT_NEAR(json["rows"][1]["optimum_gap"].get<double>(), 0.0, 1e-9);
  settings.optimum = false;
  const auto without =
      evaluate({generateTierScenes(Tier::One, 1, 5)}, settings, model(), test::kinematicTime());
  EXPECT_FALSE(without[0].optimal_time_s.has_value());
  EXPECT_THAT(markdownTable(without), ::testing::Not(HasSubstr("Opt. Gap")));
}

}  // namespace
}  // namespace busboy
