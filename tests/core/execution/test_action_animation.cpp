// Playing an action back for the 3D view: the arm on its trajectory, items riding with the
// gripper, pulled items sliding, and the outcome at the end.
#include "action_animation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "design_motion.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/policy.h"

namespace busboy {
namespace {

const PlacedItem& item(const AnimationFrame& f, const std::string& id) {
  for (const PlacedItem& p : f.items) {
    if (p.id == id) return p;
  }
  throw std::runtime_error("no item " + id + " in the frame");
}

double stepStart(const MotionPlan& plan, const std::string& label) {
  double t = 0.0;
  for (const MotionStep& s : plan.steps) {
    if (s.label == label) return t;
    t += s.duration;
  }
  throw std::runtime_error("no step " + label);
}

const MotionStep& step(const MotionPlan& plan, const std::string& label) {
  for (const MotionStep& s : plan.steps) {
    if (s.label == label) return s;
  }
  throw std::runtime_error("no step " + label);
}

Item dish(const std::string& id, Kind kind, double x, double y) {
  return Item{id, kind, UtensilVariant::None, x, y, 0.0};
}

struct Played {
  Action action;
  TableState before;
  MotionPlan plan;
  StepOutcome outcome;
};

Played play(const Action& action, const TableState& before) {
  const OutcomeSimulator sim(defaultPlanningModel(), NoiseModel::off());
  Rng rng(1);
  return Played{action, before, *test::designMotion().expand(action, before),
                sim.apply(before, action, rng)};
}

TEST(ActionAnimation, StartsAtHomeAndEndsWithTheOutcome) {
  const TableState before(TableSize{}, {Stack{{dish("cup-1", Kind::Cup, 0.1, 0.05)}},
                                        Stack{{dish("bowl-1", Kind::Bowl, -0.2, 0.0)}}});
  const Played p = play(makeSingleGrasp(before, {0, 0}, 0.4, defaultPlanningModel()), before);
  const ActionAnimation animation(test::designMotion(), p.action, p.plan, p.before, p.outcome,
                                  defaultCell());
  EXPECT_NEAR(animation.duration(), p.plan.duration, 1e-12);
  const AnimationFrame start = animation.at(0.0);
  EXPECT_EQ(start.joints, test::designMotion().home());
  EXPECT_NEAR((item(start, "cup-1").pose.translation() - Eigen::Vector3d(0.1, 0.05, 0.0)).norm(),
              0.0, 1e-12);
  const AnimationFrame end = animation.at(animation.duration());
  EXPECT_EQ(end.joints, p.plan.steps.back().end);
  // The cup lies in the bin, the bowl where it was.
  const Vec2 bin = defaultCell().bin.centre;
  EXPECT_LT(std::abs(item(end, "cup-1").pose.translation().x() - bin.x), 0.15);
  EXPECT_LT(std::abs(item(end, "cup-1").pose.translation().y() - bin.y), 0.15);
  EXPECT_NEAR((item(end, "bowl-1").pose.translation() - Eigen::Vector3d(-0.2, 0.0, 0.0)).norm(),
              0.0, 1e-12);
}

TEST(ActionAnimation, TheArmFollowsTheStepsAndTheCupRidesWithTheTool) {
  const TableState before(TableSize{}, {Stack{{dish("cup-1", Kind::Cup, 0.1, 0.05)}}});
  const Played p = play(makeSingleGrasp(before, {0, 0}, 0.4, defaultPlanningModel()), before);
  const ActionAnimation animation(test::designMotion(), p.action, p.plan, p.before, p.outcome,
                                  defaultCell());
  // At each step's start the joints are where the step before ended.
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < p.plan.steps.size(); ++i) {
    t += p.plan.steps[i].duration;
    const AnimationFrame f = animation.at(t + 1e-9);
    for (std::size_t j = 0; j < kArmJoints; ++j)
      EXPECT_NEAR(f.joints[j], p.plan.steps[i].end[j], 1e-5) << p.plan.steps[i].label;
  }
  // Half way to the bin the cup is lifted and keeps its offset from the tool.
  const double mid = stepStart(p.plan, "to bin") + 0.5 * step(p.plan, "to bin").duration;
  const AnimationFrame f = animation.at(mid);
  const Eigen::Isometry3d tool = toolPose(test::designMotion().robot(), f.joints);
  const Eigen::Isometry3d at_close =
      toolPose(test::designMotion().robot(), step(p.plan, "close").end);
  const Eigen::Vector3d expected = tool * at_close.inverse() * Eigen::Vector3d(0.1, 0.05, 0.0);
  EXPECT_NEAR((item(f, "cup-1").pose.translation() - expected).norm(), 0.0, 1e-9);
  EXPECT_GT(item(f, "cup-1").pose.translation().z(), 0.05);
  // The fingers are closed on the cup's walls then.
  EXPECT_NEAR(f.gripper_width, 0.006, 1e-9);
}

TEST(ActionAnimation, APulledCupSlidesAndAStackedCupLandsOnItsTarget) {
  const TableState before(TableSize{}, {Stack{{dish("cup-1", Kind::Cup, -0.15, 0.0)}},
                                        Stack{{dish("cup-2", Kind::Cup, 0.15, 0.0)}}});
  Rng rng(1);
  const Decision pull = makePolicy("pull")->decide(before, rng);
  ASSERT_TRUE(std::holds_alternative<PullGrasp>(pull.action));
  const Played p = play(pull.action, before);
  const ActionAnimation animation(test::designMotion(), p.action, p.plan, p.before, p.outcome,
                                  defaultCell());
  const PullGrasp& pg = std::get<PullGrasp>(pull.action);
  const Eigen::Vector3d start = item(animation.at(0.0), pg.pull.moved).pose.translation();
  const double half = stepStart(p.plan, "drag") + 0.5 * step(p.plan, "drag").duration;
  const Eigen::Vector3d moved = item(animation.at(half), pg.pull.moved).pose.translation() - start;
  EXPECT_NEAR(moved.x(), 0.5 * pg.pull.displacement.x, 1e-9);
  EXPECT_NEAR(moved.y(), 0.5 * pg.pull.displacement.y, 1e-9);

  const Decision stack = makePolicy("stack")->decide(before, rng);
  ASSERT_TRUE(std::holds_alternative<StackGrasp>(stack.action));
  const Played s = play(stack.action, before);
  const ActionAnimation stacking(test::designMotion(), s.action, s.plan, s.before, s.outcome,
                                 defaultCell());
  const StackMove& move = std::get<StackGrasp>(stack.action).stack;
  // Just after the stack's release, before the final grasp closes: the cup stands on the other.
  double release = 0.0;
  for (const MotionStep& st : s.plan.steps) {
    release += st.duration;
    if (st.label == "release") break;
  }
  const AnimationFrame f = stacking.at(release + 0.01);
  const TableState mid = applyNominal(before, Action{move});
  const Item& placed = mid.item(*mid.locate(move.moved));
  EXPECT_NEAR(item(f, move.moved).pose.translation().x(), placed.x, 1e-9);
  EXPECT_NEAR(item(f, move.moved).pose.translation().y(), placed.y, 1e-9);
  EXPECT_NEAR(item(f, move.moved).pose.translation().z(), 0.020, 1e-9);
}

TEST(ActionAnimation, ABarePullLeavesTheCupWhereItWasDragged) {
  const TableState before(TableSize{}, {Stack{{dish("cup-1", Kind::Cup, -0.15, 0.0)}},
                                        Stack{{dish("cup-2", Kind::Cup, 0.15, 0.0)}}});
  Rng rng(1);
  const Decision decision = makePolicy("pull")->decide(before, rng);
  ASSERT_TRUE(std::holds_alternative<PullGrasp>(decision.action));
  const Pull pull = std::get<PullGrasp>(decision.action).pull;
  const Played p = play(Action{pull}, before);
  const ActionAnimation animation(test::designMotion(), p.action, p.plan, p.before, p.outcome,
                                  defaultCell());
  const Eigen::Vector3d start = item(animation.at(0.0), pull.moved).pose.translation();
  // During the lift after the drag, and on the way home, the cup stays where it was dragged to.
  for (const char* label : {"lift", "home"}) {
    const double t = stepStart(p.plan, label) + 0.5 * step(p.plan, label).duration;
    const Eigen::Vector3d moved = item(animation.at(t), pull.moved).pose.translation() - start;
    EXPECT_NEAR(moved.x(), pull.displacement.x, 1e-9) << label;
    EXPECT_NEAR(moved.y(), pull.displacement.y, 1e-9) << label;
  }
  // The fingers, closed for the internal pull, are open again at the end.
  EXPECT_NEAR(animation.at(animation.duration()).gripper_width, 0.085, 1e-12);
}

}  // namespace
}  // namespace busboy
