// The three policies: allowed, progressing, pure, and faithful to the paper's algorithms.
#include "planning/policies.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "scenario/tiers.h"
#include "scene_builders.h"
#include "sim/outcome_simulator.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::model;
using ::testing::HasSubstr;

const std::vector<std::string> kPolicies{"random", "pull", "stack"};

Kind kindOf(const TableState& s, const std::string& id) { return s.item(*s.locate(id)).kind; }

TEST(Policies, MakePolicyKnowsTheThreeNames) {
  for (const std::string& name : kPolicies) EXPECT_EQ(makePolicy(name)->name(), name);
  EXPECT_EQ(policyNames().size(), 4U);
  try {
    (void)makePolicy("greedy-bogus");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("greedy-bogus"));
  }
}

TEST(Policies, DecideOnAnEmptyTableThrows) {
  const TableState empty;
  for (const std::string& name : kPolicies) {
    Rng rng(1);
    EXPECT_THROW((void)makePolicy(name)->decide(empty, rng), std::invalid_argument) << name;
  }
}

// Every tier, many seeds, noise off: allowed, ends in a grasp, clears within `items` decisions.
TEST(Policies, ClearEveryTierWithAllowedDecisionsWhenNoiseIsOff) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  for (const Tier tier : allTiers()) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const TableState scene = generateScene(tier, seed);
      for (const std::string& name : kPolicies) {
        const auto policy = makePolicy(name);
        Rng rng(seed);
        Rng outcome_rng(seed + 100);
        TableState state = scene;
        std::size_t decisions = 0;
        while (!state.empty() && decisions <= scene.itemCount()) {
          const Decision d = policy->decide(state, rng);
          ++decisions;
          const Result<void> v = isAllowed(d.action, state, model());
          ASSERT_TRUE(v.ok()) << name << " tier " << toString(tier) << " seed " << seed << ": "
                              << describe(d.action) << ": " << v.reason;
          ASSERT_NE(finalGrasp(d.action), nullptr) << describe(d.action);
          EXPECT_FALSE(d.reason.empty());
          const StepOutcome out = sim.apply(state, d.action, outcome_rng);
          EXPECT_FALSE(out.binned.empty()) << "no progress: " << describe(d.action);
          state = out.state;
        }
        EXPECT_TRUE(state.empty()) << name << " tier " << toString(tier) << " seed " << seed;
        EXPECT_LE(decisions, scene.itemCount()) << name << " tier " << toString(tier);
      }
    }
  }
}

// Noise on: whatever state the noise leaves behind (missed stacks, pulls that stop short), and on
// randomly jittered scenes, no policy ever proposes a forbidden action.
TEST(Policies, NeverProposeAForbiddenActionUnderNoise) {
  const OutcomeSimulator sim(model(), NoiseModel{});
  int decisions = 0;
  for (const Tier tier : allTiers()) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      // Jitter the generated scene; keep only jittered stacks that stay on the table and clear.
      TableState scene = generateScene(tier, seed);
      Rng jitter(seed * 7919);
      for (std::size_t k = 0; k < scene.stacks().size(); ++k) {
        TableState tried = scene;
        tried.moveStack(k, Vec2{jitter.uniform(-0.03, 0.03), jitter.uniform(-0.03, 0.03)});
        bool on_table = true;
        for (const Footprint& f : stackFootprints(tried.stack(k), model().cell.tableware)) {
          on_table = on_table && tableMargin(f, tried.table()) >= 0.0;
        }
        if (on_table && !findOverlap(tried, model().cell.tableware)) scene = tried;
      }
      for (const std::string& name : kPolicies) {
        const auto policy = makePolicy(name);
        Rng rng(seed);
        Rng outcome_rng(seed + 1);
        TableState state = scene;
        for (std::size_t step = 0; !state.empty() && step < 3 * scene.itemCount(); ++step) {
          const Decision d = policy->decide(state, rng);
          ++decisions;
          const Result<void> v = isAllowed(d.action, state, model());
          ASSERT_TRUE(v.ok()) << name << " tier " << toString(tier) << " seed " << seed << " step "
                              << step << ": " << describe(d.action) << ": " << v.reason;
          ASSERT_NE(finalGrasp(d.action), nullptr);
          state = sim.apply(state, d.action, outcome_rng).state;
        }
      }
    }
  }
  EXPECT_GT(decisions, 300);
}

TEST(Policies, DecisionsArePureFunctionsOfStateAndSeed) {
  for (const Tier tier : allTiers()) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const TableState scene = generateScene(tier, seed);
      const TableState copy = scene;
      for (const std::string& name : kPolicies) {
        const auto policy = makePolicy(name);
        Rng r1(seed * 31);
        Rng r2(seed * 31);
        const Decision d1 = policy->decide(scene, r1);
        const Decision d2 = policy->decide(scene, r2);
        EXPECT_EQ(d1.action, d2.action) << name;
        EXPECT_EQ(d1.reason, d2.reason) << name;
        EXPECT_EQ(r1.next(), r2.next()) << name << ": the generators drew differently";
        EXPECT_EQ(scene, copy) << name << " modified the observed state";
      }
    }
  }
}

// Algorithm 2: utensils into bowls first, for as long as loose utensils and open bowls remain.
TEST(StackPolicy, PutsUtensilsIntoBowlsFirstOnTierOne) {
  const auto policy = makePolicy("stack");
  const OutcomeSimulator sim(model(), NoiseModel::off());
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    TableState state = generateScene(Tier::One, seed);
    Rng rng(seed);
    Rng outcome_rng(seed);
    int utensil_moves = 0;
    const auto remain = [](const TableState& s) {
      bool utensil = false;
      bool bowl_open = false;
      for (const Stack& st : s.stacks()) {
        utensil = utensil || st.bottom().kind == Kind::Utensil;
        bowl_open = bowl_open || st.top().kind == Kind::Bowl;
      }
      return utensil && bowl_open;
    };
    while (remain(state)) {
      const Decision d = policy->decide(state, rng);
      const auto* sg = std::get_if<StackGrasp>(&d.action);
      ASSERT_NE(sg, nullptr) << "seed " << seed << " move " << utensil_moves << ": "
                             << describe(d.action);
      EXPECT_EQ(kindOf(state, sg->stack.moved), Kind::Utensil) << describe(d.action);
      EXPECT_EQ(kindOf(state, sg->stack.onto), Kind::Bowl) << describe(d.action);
      // The grasp takes the bowl with the utensil in it.
      ASSERT_EQ(sg->grasp.targets.size(), 1U);
      EXPECT_EQ(sg->grasp.targets[0], state.stack(state.locate(sg->stack.onto)->stack).bottom().id);
      state = sim.apply(state, d.action, outcome_rng).state;
      ++utensil_moves;
    }
    EXPECT_EQ(utensil_moves, 4) << "seed " << seed << ": four utensils, four bowls";
  }
}

TEST(StackPolicy, StacksAnExistingPairWhenNoUtensilAndBowlRemain) {
  const TableState s = test::loose({cup("cup-1", -0.2, 0.0), cup("cup-2", 0.2, 0.1)});
  Rng rng(3);
  const Decision d = makePolicy("stack")->decide(s, rng);
  const auto* sg = std::get_if<StackGrasp>(&d.action);
  ASSERT_NE(sg, nullptr) << describe(d.action);
  EXPECT_TRUE(isAllowed(d.action, s, model()));
  // Algorithm 2 grasps the result, so both cups go in one trip.
  EXPECT_EQ(applyNominal(s, d.action).itemCount(), 0U);
}

// The baseline is stack-agnostic: only the top of a stack, one item per trip.
TEST(RandomPolicy, GraspsOnlyTheTopOfAStack) {
  const TableState s = test::stacks(
      {{bowl("bowl-1", 0.1, 0.0), cup("cup-1", 0.1, 0.0), fork("fork-1", 0.1, 0.0, 0.4)},
       {cup("cup-2", -0.2, 0.1)}});
  const auto policy = makePolicy("random");
  const OutcomeSimulator sim(model(), NoiseModel::off());
  int from_stack = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const Decision d = policy->decide(s, rng);
    const auto* g = std::get_if<Grasp>(&d.action);
    ASSERT_NE(g, nullptr);
    ASSERT_EQ(g->targets.size(), 1U);
    EXPECT_THAT((std::vector<std::string>{"fork-1", "cup-2"}), ::testing::Contains(g->targets[0]));
    from_stack += g->targets[0] == "fork-1" ? 1 : 0;
    Rng outcome_rng(seed);
    const StepOutcome out = sim.apply(s, d.action, outcome_rng);
    EXPECT_EQ(out.binned, g->targets);
    EXPECT_EQ(out.state.itemCount(), 3U);
  }
  EXPECT_GT(from_stack, 0);
  EXPECT_LT(from_stack, 40);
}

// Algorithm 1: a multi-object grasp now if possible, else a pull-grasp, else a single grasp.
TEST(PullPolicy, PrefersAnImmediateMultiGrasp) {
  const TableState s = test::loose({cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0),
                                    cup("cup-c", -0.2, -0.2), cup("cup-d", -0.1, -0.2)});
  Rng rng(5);
  const Decision d = makePolicy("pull")->decide(s, rng);
  const auto* g = std::get_if<Grasp>(&d.action);
  ASSERT_NE(g, nullptr) << describe(d.action);
  EXPECT_THAT(g->targets, ::testing::UnorderedElementsAre("cup-c", "cup-d"));
  EXPECT_TRUE(isAllowed(d.action, s, model()));
}

TEST(PullPolicy, PullsWhenNothingIsAdjacent) {
  const TableState s = test::loose({cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0)});
  Rng rng(5);
  const Decision d = makePolicy("pull")->decide(s, rng);
  const auto* pg = std::get_if<PullGrasp>(&d.action);
  ASSERT_NE(pg, nullptr) << describe(d.action);
  EXPECT_THAT((std::vector<std::string>{pg->pull.moved, pg->pull.toward}),
              ::testing::UnorderedElementsAre("cup-a", "cup-b"));
  EXPECT_TRUE(isAllowed(d.action, s, model()));
  EXPECT_EQ(applyNominal(s, d.action).itemCount(), 0U);
}

TEST(PullPolicy, FallsBackToASingleGraspWhenNothingCombines) {
  const TableState s = test::loose({cup("cup-a", -0.15, 0.0), bowl("bowl-b", 0.15, 0.0)});
  Rng rng(5);
  const Decision d = makePolicy("pull")->decide(s, rng);
  const auto* g = std::get_if<Grasp>(&d.action);
  ASSERT_NE(g, nullptr) << describe(d.action);
  EXPECT_EQ(g->targets.size(), 1U);
  EXPECT_TRUE(isAllowed(d.action, s, model()));
}

}  // namespace
}  // namespace busboy
