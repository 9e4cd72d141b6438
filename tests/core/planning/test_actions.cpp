// Action value types (describe, actionName, finalGrasp) and isAllowed() against tampered actions.
#include "planning/action.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::model;
using ::testing::HasSubstr;
using ::testing::Not;

// cup-a and cup-b 0.3 apart with a free corridor; cup-c and cup-d already adjacent; a bowl and
// a fork that can go into it.
class ActionsTest : public ::testing::Test {
 protected:
  TableState scene = test::loose({cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0),
                                  bowl("bowl-1", 0.0, 0.18), fork("fork-1", 0.2, -0.2, 0.0),
                                  cup("cup-c", -0.2, -0.2), cup("cup-d", -0.1, -0.2)});
  ItemLocation at(const TableState& s, const std::string& id) const { return *s.locate(id); }

  Grasp single() const { return makeSingleGrasp(scene, at(scene, "cup-a"), 0.0, model()); }
  Grasp multi() const {
    return makeMultiGrasp(scene, at(scene, "cup-c"), at(scene, "cup-d"), model());
  }
  Pull pull() const {
    Result<Pull> p = planPull(scene, at(scene, "cup-a").stack, at(scene, "cup-b").stack, model());
    EXPECT_TRUE(p) << p.reason;
    return *p.value;
  }
  StackMove stack() const {
    Result<StackMove> p =
        planStack(scene, at(scene, "fork-1"), at(scene, "bowl-1").stack, 0.0, model());
    EXPECT_TRUE(p) << p.reason;
    return *p.value;
  }
  PullGrasp pullGrasp() const {
    const Pull p = pull();
    const TableState after = applyNominal(scene, Action{p});
    return PullGrasp{p, makeMultiGrasp(after, at(after, "cup-a"), at(after, "cup-b"), model())};
  }
  StackGrasp stackGrasp() const {
    const StackMove m = stack();
    const TableState after = applyNominal(scene, Action{m});
    return StackGrasp{m, makeSingleGrasp(after, at(after, "bowl-1"), 1.0, model())};
  }
};

TEST_F(ActionsTest, ActionNames) {
  EXPECT_EQ(actionName(Action{single()}), "grasp");
  EXPECT_EQ(actionName(Action{multi()}), "multi-grasp");
  EXPECT_EQ(actionName(Action{pull()}), "pull");
  EXPECT_EQ(actionName(Action{stack()}), "stack");
  EXPECT_EQ(actionName(Action{pullGrasp()}), "pull-grasp");
  EXPECT_EQ(actionName(Action{stackGrasp()}), "stack-grasp");
}

TEST_F(ActionsTest, DescribeIsOneLineWithIdsAndNumbers) {
  const std::string g = describe(Action{single()});
  EXPECT_THAT(g, HasSubstr("cup-a"));
  EXPECT_THAT(g, HasSubstr("(-0.105, 0.000, 0.075)"));
  EXPECT_THAT(g, HasSubstr("theta 0.000"));

  const std::string m = describe(Action{multi()});
  EXPECT_THAT(m, HasSubstr("multi-grasp"));
  EXPECT_THAT(m, HasSubstr("cup-c"));
  EXPECT_THAT(m, HasSubstr("cup-d"));
  EXPECT_THAT(m, HasSubstr("(-0.150, -0.200, 0.075)"));

  // Internal pull: starts half the base radius inside cup-a, 0.015 up, travels 0.205.
  const std::string p = describe(Action{pull()});
  EXPECT_THAT(p, HasSubstr("cup-a"));
  EXPECT_THAT(p, HasSubstr("cup-b"));
  EXPECT_THAT(p, HasSubstr("(-0.134, 0.000, 0.015)"));
  EXPECT_THAT(p, HasSubstr("(0.071, 0.000, 0.015)"));
  EXPECT_THAT(p, HasSubstr("1.571"));

  const std::string s = describe(Action{stack()});
  EXPECT_THAT(s, HasSubstr("fork-1"));
  EXPECT_THAT(s, HasSubstr("bowl-1"));
  EXPECT_THAT(s, HasSubstr("(0.200, -0.200, 0.015)"));
  EXPECT_THAT(s, HasSubstr("(0.000, 0.180, 0.020)"));

  const std::string pg = describe(Action{pullGrasp()});
  EXPECT_THAT(pg, HasSubstr("pull-grasp"));
  EXPECT_THAT(pg, HasSubstr("multi-grasp [cup-a, cup-b]"));
  const std::string sg = describe(Action{stackGrasp()});
  EXPECT_THAT(sg, HasSubstr("stack-grasp"));
  EXPECT_THAT(sg, HasSubstr("grasp [bowl-1]"));

  for (const std::string& line : {g, m, p, s, pg, sg}) {
    EXPECT_THAT(line, Not(HasSubstr("\n")));
    EXPECT_FALSE(line.empty());
  }
}

TEST_F(ActionsTest, FinalGraspIsTheClosingGrasp) {
  const Action g{single()};
  EXPECT_EQ(finalGrasp(g), &std::get<Grasp>(g));
  EXPECT_EQ(finalGrasp(Action{pull()}), nullptr);
  EXPECT_EQ(finalGrasp(Action{stack()}), nullptr);
  const Action pg{pullGrasp()};
  EXPECT_EQ(finalGrasp(pg), &std::get<PullGrasp>(pg).grasp);
  const Action sg{stackGrasp()};
  EXPECT_EQ(finalGrasp(sg), &std::get<StackGrasp>(sg).grasp);
}

TEST_F(ActionsTest, IsAllowedAcceptsThePlannedActions) {
  for (const Action& a : {Action{single()}, Action{multi()}, Action{pull()}, Action{stack()},
                          Action{pullGrasp()}, Action{stackGrasp()}}) {
    const Result<void> v = isAllowed(a, scene, model());
    EXPECT_TRUE(v.ok()) << describe(a) << ": " << v.reason;
  }
}

TEST_F(ActionsTest, IsAllowedRejectsAGraspPoseOffTheRim) {
  Grasp g = single();
  g.pose.point.x += 0.01;  // radially outwards, 0.055 from the centre
  EXPECT_FALSE(isAllowed(Action{g}, scene, model()));
  Grasp h = single();
  h.pose.point.z += 0.01;
  EXPECT_FALSE(isAllowed(Action{h}, scene, model()));
  Grasp t = single();
  t.pose.theta = 0.5;  // not closing across the rim
  EXPECT_FALSE(isAllowed(Action{t}, scene, model()));
  Grasp m = multi();
  m.pose.point.y += 0.01;
  EXPECT_FALSE(isAllowed(Action{m}, scene, model()));
}

TEST_F(ActionsTest, IsAllowedRejectsAChangedPullDisplacement) {
  Pull p = pull();
  p.displacement.x -= 0.01;
  const Result<void> v = isAllowed(Action{p}, scene, model());
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.reason, HasSubstr("cup-a"));
  PullGrasp pg = pullGrasp();
  pg.pull.displacement.y += 0.01;
  EXPECT_FALSE(isAllowed(Action{pg}, scene, model()));
}

TEST_F(ActionsTest, IsAllowedRejectsAStackGraspOfAnotherStack) {
  StackGrasp sg = stackGrasp();
  const TableState after = applyNominal(scene, Action{sg.stack});
  sg.grasp = makeSingleGrasp(after, at(after, "cup-b"), 0.0, model());
  ASSERT_TRUE(isAllowed(Action{sg.grasp}, after, model())) << "the grasp alone is fine";
  const Result<void> v = isAllowed(Action{sg}, scene, model());
  EXPECT_FALSE(v.ok());
  EXPECT_FALSE(v.reason.empty());
}

TEST_F(ActionsTest, IsAllowedRejectsAPullGraspOfOtherItems) {
  PullGrasp pg = pullGrasp();
  const TableState after = applyNominal(scene, Action{pg.pull});
  pg.grasp = makeMultiGrasp(after, at(after, "cup-c"), at(after, "cup-d"), model());
  ASSERT_TRUE(isAllowed(Action{pg.grasp}, after, model())) << "the grasp alone is fine";
  const Result<void> v = isAllowed(Action{pg}, scene, model());
  EXPECT_FALSE(v.ok());
  EXPECT_FALSE(v.reason.empty());
  // A single grasp of only one of the pulled cups is not the pull-grasp either.
  pg.grasp = makeSingleGrasp(after, at(after, "cup-a"), 0.0, model());
  EXPECT_FALSE(isAllowed(Action{pg}, scene, model()));
}

TEST_F(ActionsTest, IsAllowedRejectsUnknownIds) {
  Grasp g = single();
  g.targets = {"ghost-7"};
  const Result<void> v = isAllowed(Action{g}, scene, model());
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.reason, HasSubstr("ghost-7"));
  Grasp m = multi();
  m.targets[1] = "ghost-8";
  EXPECT_FALSE(isAllowed(Action{m}, scene, model()));
  Pull p = pull();
  p.toward = "ghost-9";
  const Result<void> w = isAllowed(Action{p}, scene, model());
  EXPECT_FALSE(w.ok());
  EXPECT_THAT(w.reason, HasSubstr("ghost-9"));
  StackMove s = stack();
  s.moved = "ghost-10";
  EXPECT_FALSE(isAllowed(Action{s}, scene, model()));
  Grasp none = single();
  none.targets.clear();
  EXPECT_FALSE(isAllowed(Action{none}, scene, model()));
}

TEST(ActionIds, EveryIdOfACompoundActionIsRenamedOrNoneIs) {
  StackGrasp sg;
  sg.stack.moved = "a";
  sg.stack.onto = "b";
  sg.grasp.targets = {"b", "c"};
  const auto rename = [](const std::string& id) -> std::optional<std::string> {
    if (id == "x") return std::nullopt;
    return "true-" + id;
  };
  const std::optional<Action> out = withItemIds(Action{sg}, rename);
  ASSERT_TRUE(out.has_value());
  const auto& renamed = std::get<StackGrasp>(*out);
  EXPECT_EQ(renamed.stack.moved, "true-a");
  EXPECT_EQ(renamed.stack.onto, "true-b");
  EXPECT_EQ(renamed.grasp.targets, (std::vector<std::string>{"true-b", "true-c"}));
  Pull pull;
  pull.moved = "a";
  pull.toward = "x";
  EXPECT_FALSE(withItemIds(Action{pull}, rename).has_value());
}

}  // namespace
}  // namespace busboy
