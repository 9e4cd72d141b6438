// The allowability rules of Section IV-B at their edges: multi-object grasp, pull, stack.
#include "planning/rules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::loose;
using test::model;
using ::testing::HasSubstr;

// Two cups on the x axis whose facing rim points are `gap` apart.
TableState twoCups(double gap) {
  const double half = 0.5 * (gap + 2.0 * 0.045);
  return loose({cup("cup-a", -half, 0.0), cup("cup-b", half, 0.0)});
}

// -------------------------------------------------------------- multi-object grasp

TEST(MultiGraspRule, AllowsTwoCupsJustInsideTheOpening) {
  const TableState s = twoCups(0.084);
  EXPECT_NEAR(multiGraspGeometry(s, {0, 0}, {1, 0}, model()).lateral_distance, 0.084, 1e-12);
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_TRUE(v.ok()) << v.reason;
  EXPECT_TRUE(v.reason.empty());
}

TEST(MultiGraspRule, RefusesTwoCupsJustOutsideTheOpening) {
  const TableState s = twoCups(0.086);
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.reason, HasSubstr("cup-a"));
  EXPECT_THAT(v.reason, HasSubstr("cup-b"));
}

TEST(MultiGraspRule, RefusesALateralDistanceOfExactlyTheOpening) {
  // Nudge the second cup until the computed lateral distance is the opening bit for bit.
  const double opening = model().rules.grasp_opening;
  double x = opening + 2.0 * 0.045;
  double lateral = 0.0;
  for (int i = 0; i < 200; ++i) {
    const TableState s = loose({cup("cup-a", 0.0, 0.0), cup("cup-b", x, 0.0)});
    lateral = multiGraspGeometry(s, {0, 0}, {1, 0}, model()).lateral_distance;
    if (lateral == opening) break;
    x = std::nextafter(x, lateral < opening ? 1.0 : -1.0);
  }
  ASSERT_EQ(lateral, opening);
  const TableState s = loose({cup("cup-a", 0.0, 0.0), cup("cup-b", x, 0.0)});
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_FALSE(v.ok()) << "the rule is strictly below the opening";
  EXPECT_FALSE(v.reason.empty());
}

TEST(MultiGraspRule, RefusesCupAndBowlSideBySideByHeight) {
  const TableState s = loose({cup("cup-1", -0.07, 0.0), bowl("bowl-1", 0.065, 0.0)});
  EXPECT_NEAR(unitGraspHeight(s, {0, 0}, model()), 0.075, 1e-12);
  EXPECT_NEAR(unitGraspHeight(s, {1, 0}, model()), 0.045, 1e-12);
  // Laterally they would fit: 0.135 - 0.045 - 0.085 = 0.005.
  EXPECT_LT(multiGraspGeometry(s, {0, 0}, {1, 0}, model()).lateral_distance, 0.085);
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.reason, HasSubstr("cup-1"));
  EXPECT_THAT(v.reason, HasSubstr("bowl-1"));
  EXPECT_THAT(v.reason, HasSubstr("height"));
}

TEST(MultiGraspRule, AllowsTwoUtensilsCloseTogether) {
  const TableState s = loose({fork("fork-1", 0.0, 0.0, 0.0), fork("fork-2", 0.0, 0.03, 0.0)});
  EXPECT_NEAR(multiGraspGeometry(s, {0, 0}, {1, 0}, model()).lateral_distance, 0.03, 1e-12);
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_TRUE(v.ok()) << v.reason;
}

TEST(MultiGraspRule, RefusesTwoUnitsOfOneStack) {
  const TableState s = test::stacks({{bowl("bowl-1", 0.0, 0.0), cup("cup-1", 0.0, 0.0)}});
  const Result<void> v = checkMultiGrasp(s, {0, 0}, {0, 1}, model());
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.reason, HasSubstr("bowl-1"));
  EXPECT_THAT(v.reason, HasSubstr("cup-1"));
}

// -------------------------------------------------------------- pull

TableState pullScene(std::vector<Item> extra = {}) {
  std::vector<Item> items{cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0)};
  for (Item& it : extra) items.push_back(std::move(it));
  return loose(std::move(items));
}

TEST(PullRule, AllowsAFreeCorridorAndEndsPullEndGapFromTheTarget) {
  const TableState s = pullScene();
  const Result<Pull> p = planPull(s, 0, 1, model());
  ASSERT_TRUE(p) << p.reason;
  EXPECT_TRUE(p.reason.empty());
  EXPECT_EQ(p.value->moved, "cup-a");
  EXPECT_EQ(p.value->toward, "cup-b");
  EXPECT_NEAR(p.value->displacement.x, 0.3 - 0.09 - 0.005, 1e-9);
  EXPECT_NEAR(p.value->displacement.y, 0.0, 1e-12);

  TableState after = s;
  applyNominalPull(after, *p.value);
  const Item& a = after.item(*after.locate("cup-a"));
  const Item& b = after.item(*after.locate("cup-b"));
  EXPECT_NEAR(distance(a.centre(), b.centre()) - 2.0 * 0.045, model().rules.pull_end_gap, 1e-9);
  EXPECT_EQ(b.centre(), (Vec2{0.15, 0.0}));  // the target does not move

  const Result<void> v = isAllowed(Action{*p.value}, s, model());
  EXPECT_TRUE(v.ok()) << v.reason;
  // And a multi-object grasp can follow.
  EXPECT_TRUE(checkMultiGrasp(after, *after.locate("cup-a"), *after.locate("cup-b"), model()));
}

// A utensil pulled toward another ends pull_end_gap from it too: the travel is found between
// two rectangles, whose gap along the way is not a circle's.
TEST(PullRule, AUtensilEndsPullEndGapFromAnother) {
  for (const double y : {0.03, -0.03, 0.1}) {
    const TableState s = loose({fork("fork-a", -0.15, y, 0.0), fork("fork-b", 0.12, 0.0, 0.0)});
    const Result<Pull> p = planPull(s, 0, 1, model());
    ASSERT_TRUE(p) << p.reason << " at " << y;
    TableState after = s;
    applyNominalPull(after, *p.value);
    const double gap = stackGap(stackFootprints(after.stack(0), model().cell.tableware),
                                stackFootprints(after.stack(1), model().cell.tableware));
    EXPECT_NEAR(gap, model().rules.pull_end_gap, 1e-9) << y;
  }
}

// In line, a straight drag to its place alongside would run fork-a's end into fork-b's: it
// stops where they meet, end to end, too far apart to be grasped together.
TEST(PullRule, AUtensilDragThatMeetsTheOtherOnTheWayIsRefused) {
  for (const double y : {0.0, 0.01}) {
    const TableState s = loose({fork("fork-a", -0.15, y, 0.0), fork("fork-b", 0.12, 0.0, 0.0)});
    const Result<Pull> p = planPull(s, 0, 1, model());
    ASSERT_FALSE(p) << y;
    EXPECT_THAT(p.reason, HasSubstr("the drag meets \"fork-b\" on the way")) << p.reason;
  }
}

TEST(PullRule, RefusesACupInBetweenAndNamesIt) {
  const TableState s = pullScene({cup("cup-mid", 0.0, 0.0)});
  const Result<Pull> p = planPull(s, 0, 1, model());
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("cup-mid"));
}

// A cup beside the corridor swept by cup-a (y in [-0.045, 0.045]) at `gap` from it.
Result<Pull> pullWithSideCup(double gap) {
  const TableState s = pullScene({cup("cup-side", -0.05, 0.09 + gap)});
  return planPull(s, 0, 1, model());
}

TEST(PullRule, AllowsAnItemJustOutsideTheCorridorClearance) {
  const Result<Pull> p = pullWithSideCup(0.006);
  EXPECT_TRUE(p) << p.reason;
}

TEST(PullRule, RefusesAnItemJustInsideTheCorridorClearance) {
  const Result<Pull> p = pullWithSideCup(0.004);
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("cup-side"));
}

TEST(PullRule, RefusesAnItemTouchingTheCorridor) {
  const Result<Pull> p = pullWithSideCup(0.0);
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("cup-side"));
}

TEST(PullRule, RefusesACupTowardABowlByHeight) {
  const TableState s = loose({cup("cup-a", -0.15, 0.0), bowl("bowl-b", 0.15, 0.0)});
  const Result<Pull> p = planPull(s, 0, 1, model());
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("height"));
  EXPECT_FALSE(planPull(s, 1, 0, model()));
}

TEST(PullRule, RefusesADishTowardAUtensil) {
  const TableState s =
      loose({cup("cup-a", -0.15, 0.0), bowl("bowl-a", -0.1, 0.2), fork("fork-b", 0.2, 0.0, 0.0)});
  for (std::size_t dish : {std::size_t{0}, std::size_t{1}}) {
    const Result<Pull> p = planPull(s, dish, 2, model());
    EXPECT_FALSE(p);
    EXPECT_FALSE(p.reason.empty());
    EXPECT_FALSE(planPull(s, 2, dish, model()));
  }
  // With the height rule relaxed the kind rule still refuses.
  PlanningModel loose_heights = makePlanningModel();
  loose_heights.rules.multi_grasp_height_threshold = 1.0;
  const Result<Pull> p = planPull(s, 1, 2, loose_heights);
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("utensil"));
}

TEST(PullRule, RefusesAStackPulledToItself) { EXPECT_FALSE(planPull(pullScene(), 0, 0, model())); }

// -------------------------------------------------------------- stack

Result<StackMove> stackOnto(const Item& moved, const Item& onto) {
  const TableState s = loose({moved, onto});
  return planStack(s, {0, 0}, 1, 0.3, model());
}

TEST(StackRule, CupOntoBowlAllowedBowlOntoCupRefused) {
  const Item c = cup("cup-1", -0.15, 0.0);
  const Item b = bowl("bowl-1", 0.15, 0.0);
  const Result<StackMove> ok = stackOnto(c, b);
  ASSERT_TRUE(ok) << ok.reason;
  EXPECT_EQ(ok.value->moved, "cup-1");
  EXPECT_EQ(ok.value->onto, "bowl-1");
  const Result<StackMove> no = stackOnto(bowl("bowl-1", -0.15, 0.0), cup("cup-1", 0.15, 0.0));
  EXPECT_FALSE(no);
  EXPECT_THAT(no.reason, HasSubstr("bowl"));
  EXPECT_THAT(no.reason, HasSubstr("cup"));
}

TEST(StackRule, EqualRadiiAllowed) {
  EXPECT_TRUE(stackOnto(cup("cup-1", -0.15, 0.0), cup("cup-2", 0.15, 0.0)));
  EXPECT_TRUE(stackOnto(bowl("bowl-1", -0.15, 0.0), bowl("bowl-2", 0.15, 0.0)));
}

TEST(StackRule, UtensilOntoAnythingAllowed) {
  const Item u = fork("fork-1", -0.2, 0.15, 0.0);
  for (const Item& target :
       {cup("cup-1", 0.15, -0.1), bowl("bowl-1", 0.15, -0.1), fork("fork-2", 0.15, -0.1, 1.0)}) {
    const Result<StackMove> p = stackOnto(u, target);
    EXPECT_TRUE(p) << target.id << ": " << p.reason;
  }
}

TEST(StackRule, CupOntoUtensilRefused) {
  const Result<StackMove> p = stackOnto(cup("cup-1", -0.15, 0.0), fork("fork-1", 0.15, 0.0, 0.0));
  EXPECT_FALSE(p);
  EXPECT_FALSE(p.reason.empty());
}

TEST(StackRule, RefusesAResultBeyondTheJawHeight) {
  // Three cups: lips 0.09, 0.11, 0.13; a fourth would reach 0.15, a spread of 0.06.
  const TableState three =
      test::stacks({{cup("c1", 0.15, 0.0), cup("c2", 0.15, 0.0), cup("c3", 0.15, 0.0)},
                    {cup("c4", -0.15, 0.0)}});
  const Result<StackMove> p = planStack(three, {1, 0}, 0, 0.0, model());
  EXPECT_FALSE(p);
  EXPECT_THAT(p.reason, HasSubstr("0.060"));
  // Bowl in bowl (lips 0.06, 0.08), then a cup on the upper bowl's floor: lip 0.115, spread 0.055.
  const TableState bowls =
      test::stacks({{bowl("b1", 0.15, 0.0), bowl("b2", 0.15, 0.0)}, {cup("c1", -0.15, 0.0)}});
  const Result<StackMove> q = planStack(bowls, {1, 0}, 0, 0.0, model());
  EXPECT_FALSE(q);
  EXPECT_THAT(q.reason, HasSubstr("0.055"));
  // Two cups are still fine: 0.04.
  const TableState two =
      test::stacks({{cup("c1", 0.15, 0.0), cup("c2", 0.15, 0.0)}, {cup("c3", -0.15, 0.0)}});
  EXPECT_TRUE(planStack(two, {1, 0}, 0, 0.0, model()));
}

TEST(StackRule, NominalStackPutsTheMovedItemConcentricOnTheTarget) {
  const TableState s = loose({cup("cup-1", -0.15, 0.05), bowl("bowl-1", 0.12, -0.07)});
  const Result<StackMove> p = planStack(s, {0, 0}, 1, 1.2, model());
  ASSERT_TRUE(p) << p.reason;
  EXPECT_TRUE(isAllowed(Action{*p.value}, s, model()));
  TableState after = s;
  applyNominalStack(after, *p.value);
  ASSERT_EQ(after.stacks().size(), 1U);
  const Stack& merged = after.stack(0);
  ASSERT_EQ(merged.size(), 2U);
  EXPECT_EQ(merged.bottom().id, "bowl-1");
  EXPECT_EQ(merged.top().id, "cup-1");
  EXPECT_NEAR(merged.top().x, 0.12, 1e-12);
  EXPECT_NEAR(merged.top().y, -0.07, 1e-12);
  // The place point carries the pick point by the same translation.
  EXPECT_NEAR(p.value->place.x - p.value->pick.point.x, 0.27, 1e-12);
  EXPECT_NEAR(p.value->place.y - p.value->pick.point.y, -0.12, 1e-12);
}

TEST(StackRule, RefusesStackingOntoItsOwnStack) {
  const TableState s = test::stacks({{bowl("b1", 0.0, 0.0), cup("c1", 0.0, 0.0)}});
  EXPECT_FALSE(planStack(s, {0, 1}, 0, 0.0, model()));
}

}  // namespace
}  // namespace busboy
