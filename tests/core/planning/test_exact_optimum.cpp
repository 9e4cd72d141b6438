// findOptimum and the consolidate policy against the tests' own exhaustive search over every
// action sequence the rules allow (exhaustive_reference.h), on generated scenes of 5 to 7
// items, noise off, with the simple time model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/format.h"
#include "common/rng.h"
#include "exhaustive_reference.h"
#include "gap_counts.h"
#include "planning/clearing_planner.h"
#include "planning/consolidate_policy.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning_costs.h"
#include "reference_comparison.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/evaluation.h"
#include "sim/outcome_simulator.h"

namespace busboy {
namespace {

using test::GapCounts;
using test::model;

double perStack() { return test::minSecondsPerStack(test::simpleTime().parameters()); }

// 5 to 7 items of every kind on a table small enough that pulls, stacks and multi-object
// grasps all occur.
std::vector<TableState> referenceScenes(int per_spec) {
  CellParameters cell = defaultCell();
  cell.table = TableSize{0.50, 0.42};
  const std::vector<TierSpec> specs{
      {5, 0, 0, 0, 1}, {0, 5, 0, 0, 1}, {0, 0, 6, 0, 1}, {2, 2, 2, 0, 1}, {3, 1, 2, 1, 2},
      {1, 3, 3, 2, 2}, {2, 3, 0, 1, 2}, {0, 2, 5, 2, 3}, {4, 0, 3, 1, 2}, {2, 2, 3, 3, 3},
      {3, 3, 0, 0, 1}, {1, 1, 4, 1, 2}, {0, 4, 2, 0, 1}, {3, 2, 2, 2, 2}};
  std::vector<TableState> scenes;
  for (int seed = 1; seed <= per_spec; ++seed) {
    for (std::size_t s = 0; s < specs.size(); ++s)
      scenes.push_back(generateScene(specs[s], mixSeed(static_cast<std::uint64_t>(seed), s), cell));
  }
  return scenes;
}

// Denser tables (0.34 x 0.30 m) of 5 items, each with a stack, where parts of stacks could
// pay: 300 of them.
std::vector<TableState> denseStackScenes() {
  CellParameters cell = defaultCell();
  cell.table = TableSize{0.34, 0.30};
  const std::vector<TierSpec> specs{
      {2, 2, 1, 3, 2}, {3, 2, 0, 3, 2}, {1, 3, 1, 3, 3}, {2, 3, 0, 4, 2}, {3, 1, 1, 3, 3}};
  std::vector<TableState> scenes;
  for (std::uint64_t seed = 1001; seed < 1200 && scenes.size() < 300; ++seed) {
    for (std::size_t s = 0; s < specs.size(); ++s) {
      TableState scene = generateScene(specs[s], mixSeed(seed, s), cell);
      if (std::any_of(scene.stacks().begin(), scene.stacks().end(),
                      [](const Stack& st) { return st.size() > 1; }))
        scenes.push_back(std::move(scene));
    }
  }
  return scenes;
}

// A cup or a fork lying in a bowl beside a loose one of its kind and a loose bowl (and every
// other time a cup), at random places and angles: the top item alone has its own grasp height
// (a nested cup that of the loose cup, a fork one well below the bowl's rim), and the bowl under
// it that of the loose bowl, so grasping the top part first could pay. The `count` draws that
// overlap nothing.
std::vector<TableState> nestedScenes(Kind top, std::uint64_t seed, std::size_t count) {
  Rng rng(seed);
  const double turn = 2.0 * std::numbers::pi;
  const auto item = [&](const std::string& id, Vec2 at) {
    return top == Kind::Cup ? test::cup(id, at.x, at.y)
                            : test::fork(id, at.x, at.y, rng.uniform(0.0, turn));
  };
  const std::string kind = top == Kind::Cup ? "cup" : "fork";
  std::vector<TableState> scenes;
  for (int n = 0; scenes.size() < count; ++n) {
    // One draw per statement: the operands of one expression are drawn in no fixed order.
    const double ra = rng.uniform(0.06, 0.22);
    const Vec2 a = ra * direction(rng.uniform(0.0, turn));
    const double rb = rng.uniform(0.10, 0.25);
    const Vec2 b = rb * direction(rng.uniform(0.0, turn));
    std::vector<std::vector<Item>> groups{{test::bowl("bowl-1", 0, 0), item(kind + "-1", {})},
                                          {item(kind + "-2", a)},
                                          {test::bowl("bowl-2", b.x, b.y)}};
    if (n % 2 == 1) groups.push_back({test::cup("cup-9", -a.x, -b.y)});
    TableState scene = test::stacks(std::move(groups));
    if (!findOverlap(scene, model().cell.tableware)) scenes.push_back(std::move(scene));
  }
  return scenes;
}

// Whether some action of the reference's plan grasps or moves a stack's top part alone.
bool takesPartOfAStack(const TableState& scene, const test::ReferenceOptimum& reference) {
  TableState at = scene;
  for (const Action& a : reference.actions) {
    std::vector<std::string> units;
    if (const auto* g = std::get_if<Grasp>(&a)) units = g->targets;
    if (const auto* m = std::get_if<StackMove>(&a)) units = {m->moved};
    if (const auto* m = std::get_if<StackGrasp>(&a)) units = {m->stack.moved};
    for (const std::string& id : units) {
      if (requireLocation(at, id).level > 0) return true;
    }
    at = applyNominal(at, a);
  }
  return false;
}

TEST(ExhaustiveReference, EveryActionItEnumeratesIsAllowed) {
  std::size_t checked = 0;
  for (const TableState& scene : referenceScenes(2)) {
    for (const Action& a : test::everyAllowedAction(scene, model())) {
      EXPECT_TRUE(isAllowed(a, scene, model()).ok()) << describe(a);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500U);
}

// The reference tries one rim angle: with the simple model every other gives the same cost and
// the same next state.
TEST(ExhaustiveReference, RimAnglesChangeNeitherCostNorOutcome) {
  const ActionCost& cost = test::simpleCost(false);
  std::size_t compared = 0;
  for (const TableState& s : referenceScenes(1)) {
    for (std::size_t i = 0; i < s.stacks().size(); ++i) {
      for (std::size_t j = 0; j < s.stacks().size(); ++j) {
        if (i == j) continue;
        const Result<StackMove> at_zero = planStack(s, {i, 0}, j, 0.0, model());
        for (int a = 1; a < 8 && at_zero; ++a) {
          const Result<StackMove> other =
              planStack(s, {i, 0}, j, a * std::numbers::pi / 4, model());
          ASSERT_TRUE(other.ok());
          EXPECT_NEAR(cost.estimate(Action{*other.value}, s)->expected_seconds,
                      cost.estimate(Action{*at_zero.value}, s)->expected_seconds, 1e-9);
          EXPECT_EQ(applyNominal(s, Action{*other.value}), applyNominal(s, Action{*at_zero.value}));
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 50U);
}

constexpr int kShards = 6;
constexpr int kScenesPerSpec = 15;  // 14 kinds of scene: 210 in all

// The 210 scenes of 14 kinds, the 300 dense ones, the 400 nested-cup and 200 nested-fork ones.
std::vector<TableState> everyCheckedScene() {
  std::vector<TableState> scenes = referenceScenes(kScenesPerSpec);
  for (const auto& more :
       {denseStackScenes(), nestedScenes(Kind::Cup, 7, 400), nestedScenes(Kind::Utensil, 11, 200)})
    scenes.insert(scenes.end(), more.begin(), more.end());
  return scenes;
}

// Every sixth of the 1110 scenes (so CTest runs the sixths side by side): findOptimum's plans are
// allowed step by step and it equals the reference, and consolidate, run with noise off, is never
// below it nor more than 0.5% above.
class ExhaustiveShard : public ::testing::TestWithParam<int> {};

TEST_P(ExhaustiveShard, FindOptimumIsTheReferenceAndConsolidateWithinHalfAPercent) {
  const test::ReferenceChecker checker;
  GapCounts optimum_gaps;
  GapCounts consolidate_gaps;
  std::size_t expanded = 0;
  int parts = 0;
  const std::vector<TableState> scenes = everyCheckedScene();
  for (std::size_t k = static_cast<std::size_t>(GetParam()); k < scenes.size(); k += kShards) {
    const TableState& scene = scenes[k];
    const test::ReferenceComparison c = checker.compare(scene);
    const test::ReferenceOptimum& reference = c.reference;
    expanded += reference.states_expanded;
    parts += takesPartOfAStack(scene, reference) ? 1 : 0;
    const Optimum& optimum = c.optimum;
    const RunMetrics& run = c.consolidate;
    ASSERT_TRUE(run.cleared) << "scene " << k;
    EXPECT_EQ(c.optimum_refused, "") << "scene " << k;
    EXPECT_NEAR(optimum.fastest.expected_seconds, reference.expected_seconds, 1e-6)
        << "scene " << k;
    EXPECT_GE(run.time_s, reference.expected_seconds - 1e-6) << "scene " << k;
    EXPECT_LE(run.time_s, 1.005 * reference.expected_seconds) << "scene " << k;
    optimum_gaps.add(optimum.fastest.expected_seconds, reference.expected_seconds);
    consolidate_gaps.add(run.time_s, reference.expected_seconds);
  }
  std::cout << "shard " << GetParam() << ": " << expanded << " states expanded; " << parts
            << " reference plans take part of a stack alone\n"
            << "  findOptimum over the reference: " << optimum_gaps.summary() << "\n"
            << "  consolidate over the reference: " << consolidate_gaps.summary() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Sixths, ExhaustiveShard, ::testing::Range(0, kShards));

// A bare stack as the reference plays it: dearer than a single trip of the unit it moves.
bool hasDearBareStack(const TableState& scene, const test::ReferenceOptimum& reference) {
  const ActionCost& cost = test::simpleCost(false);
  TableState at = scene;
  for (const Action& a : reference.actions) {
    if (const auto* move = std::get_if<StackMove>(&a)) {
      const Grasp alone = makeSingleGrasp(at, requireLocation(at, move->moved), 0.0, model());
      if (cost.estimate(a, at)->expected_seconds >=
          cost.estimate(Action{alone}, at)->expected_seconds)
        return true;
    }
    at = applyNominal(at, a);
  }
  return false;
}

// A bare action of one kind followed at once by a compound one of the other.
template <typename Bare, typename Compound>
bool hasOrder(const test::ReferenceOptimum& reference) {
  for (std::size_t t = 0; t + 1 < reference.actions.size(); ++t) {
    if (std::holds_alternative<Bare>(reference.actions[t]) &&
        std::holds_alternative<Compound>(reference.actions[t + 1]))
      return true;
  }
  return false;
}

// A bare action, then another trip, then the action it prepared, which the rules refuse right
// after the bare action: the second action waits for the other trip.
bool hasBlockedSecondAction(const TableState& scene, const test::ReferenceOptimum& reference) {
  TableState at = scene;
  for (std::size_t t = 0; t + 2 < reference.actions.size(); ++t) {
    const Action& a = reference.actions[t];
    TableState next = applyNominal(at, a);
    if (!finalGrasp(a) && finalGrasp(reference.actions[t + 1]) &&
        !isAllowed(reference.actions[t + 2], next, model()).ok())
      return true;
    at = std::move(next);
  }
  return false;
}

// The optimum needs a partner beyond the three stacks nearest to one it builds on.
bool needsFarPartner(const TableState& scene, const test::ReferenceOptimum& reference) {
  CandidateOptions nearest;
  nearest.build_only_when_cheaper = false;
  nearest.build_partners = 3;
  const Plan plan = planFromCandidates(
      scene, tripCandidates(scene, model(), test::simpleCost(false), nearest), {});
  return plan.expected_seconds > reference.expected_seconds + 1e-6;
}

// A bowl whose grasp height a cup far away lifts into the window of another cup: the bare
// stack costs more than carrying that cup alone, and pays for the pull-grasp it allows.
TableState dearStackScene() {
  return test::loose({test::bowl("bowl-1", 0.05, 0.0), test::cup("cup-1", 0.30, 0.0),
                      test::cup("cup-2", -0.30, 0.20)});
}

// The first generated scene from `from` on whose reference plan `holds` (a plan of equal cost
// can replace another when the planner's numbers move in their last digits, so the scene is
// searched for, not fixed); the reference of each scene tried.
using Holds = std::function<bool(const TableState&, const test::ReferenceOptimum&)>;
std::pair<TableState, test::ReferenceOptimum> firstHolding(const std::vector<TableState>& scenes,
                                                           std::size_t from, const Holds& holds) {
  for (std::size_t k = from; k < scenes.size() && k < from + 40; ++k) {
    test::ReferenceOptimum reference =
        test::exhaustiveOptimum(scenes[k], model(), test::simpleCost(false), perStack());
    if (holds(scenes[k], reference)) {
      std::cout << "  generated scene no. " << k << " holds the pattern\n";
      return {scenes[k], std::move(reference)};
    }
  }
  throw std::runtime_error("no generated scene from no. " + std::to_string(from) +
                           " on holds the pattern");
}

// The four patterns issue 16 found, each in a scene that is checked to hold it: every one is
// solved exactly by findOptimum, and by consolidate within 0.5% with noise off.
TEST(ExhaustiveReference, SolvesTheScenesOfEachPatternExactly) {
  const std::vector<TableState> generated = referenceScenes(kScenesPerSpec);
  struct Case {
    std::string pattern;
    std::pair<TableState, test::ReferenceOptimum> scene;
  };
  const ActionCost& cost = test::simpleCost(false);
  const TableState dear = dearStackScene();
  const test::ReferenceOptimum dear_reference =
      test::exhaustiveOptimum(dear, model(), cost, perStack());
  ASSERT_TRUE(hasDearBareStack(dear, dear_reference));
  const std::vector<Case> cases{
      {"a bare stack dearer than a trip", {dear, dear_reference}},
      {"a bare pull, then a stack-grasp",
       firstHolding(generated, 58,
                    [](const TableState&, const test::ReferenceOptimum& r) {
                      return hasOrder<Pull, StackGrasp>(r);
                    })},
      {"a bare stack, then a pull-grasp",
       firstHolding(generated, 49,
                    [](const TableState&, const test::ReferenceOptimum& r) {
                      return hasOrder<StackMove, PullGrasp>(r);
                    })},
      {"a second action blocked until another trip",
       firstHolding(generated, 105, hasBlockedSecondAction)},
      {"a partner beyond the three nearest", firstHolding(generated, 107, needsFarPartner)},
  };
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  const ConsolidatePolicy consolidate(model(), cost);
  for (const Case& c : cases) {
    const auto& [scene, reference] = c.scene;
    EXPECT_NEAR(findOptimum(scene, model(), cost).fastest.expected_seconds,
                reference.expected_seconds, 1e-6)
        << c.pattern;
    const RunMetrics run = runEpisode(scene, consolidate, simulator, test::simpleTime(), 1);
    EXPECT_LE(run.time_s, 1.005 * reference.expected_seconds) << c.pattern;
  }
}

// With noise off no policy run beats the optimum column of busboy-eval on the tiers' tables,
// with both time models: consolidate's trips at every later state are candidates of the first,
// but for a trip it begins anew after a bare action (clearing_planner.h).
TEST(ExhaustiveReference, NoNoiseOffRunBeatsTheOptimumOnAnyTier) {
  const OutcomeSimulator simulator(model(), NoiseModel::off());
  struct Model {
    const TimeModel& time;
    const ActionCost& cost;
    int scenes;
  };
  const std::vector<Model> models{{test::simpleTime(), test::simpleCost(false), 6},
                                  {test::kinematicTime(), test::kinematicCost(false), 2}};
  int runs = 0;
  for (const Model& m : models) {
    const ConsolidatePolicy consolidate(model(), m.cost);
    for (const Tier tier : allTiers()) {
      const SceneSet set = generateTierScenes(tier, m.scenes, 7);
      for (std::size_t k = 0; k < set.scenes.size(); ++k) {
        const Optimum optimum = findOptimum(set.scenes[k], model(), m.cost);
        ASSERT_TRUE(optimum.fastest.exact) << toString(tier) << " scene " << k;
        EpisodeOptions options;
        options.record_actions = false;
        const RunMetrics run =
            runEpisode(set.scenes[k], consolidate, simulator, m.time, set.seeds[k], options);
        EXPECT_GE(run.time_s, optimum.fastest.expected_seconds - 1e-6)
            << m.time.name() << ", tier " << toString(tier) << ", scene " << k;
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 40);
}

}  // namespace
}  // namespace busboy
