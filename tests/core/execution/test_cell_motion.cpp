// How the cell's arm executes the planned primitives: the motion steps of each action, their
// durations, and the kinematic time model built on them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "../kinematics/kinematics_test_support.h"
#include "design_motion.h"
#include "execution/cell_motion.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/kinematic_time_model.h"

namespace busboy {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TableState oneItem(Item item) { return TableState(TableSize{}, {Stack{{std::move(item)}}}); }

Item cupAt(double x, double y) { return Item{"cup-1", Kind::Cup, UtensilVariant::None, x, y, 0.0}; }

std::vector<std::string> labels(const MotionPlan& plan) {
  std::vector<std::string> out;
  for (const MotionStep& s : plan.steps) out.push_back(s.label);
  return out;
}

// The plan of an action the arm can execute (the test fails with the reason otherwise).
MotionPlan feasible(Result<MotionPlan> plan) {
  if (!plan) throw std::runtime_error("infeasible: " + plan.reason);
  return std::move(*plan.value);
}

double sumOfSteps(const MotionPlan& plan) {
  double sum = 0.0;
  for (const MotionStep& s : plan.steps) sum += s.duration;
  return sum;
}

// The checks every feasible plan must pass: durations add up, it ends at home, each arm step
// stays in the home branch.
void expectWellFormed(const MotionPlan& plan, const CellMotion& motion, const std::string& what) {
  ASSERT_FALSE(plan.steps.empty()) << what;
  EXPECT_GT(plan.duration, 0.0) << what;
  EXPECT_NEAR(plan.duration, sumOfSteps(plan), 1e-9) << what;
  EXPECT_LT(test::jointDistance(plan.steps.back().end, motion.home()), 1e-12) << what;
  for (const MotionStep& s : plan.steps) {
    EXPECT_GE(s.duration, 0.0) << what << " " << s.label;
    EXPECT_TRUE(motion.robot().withinLimits(s.end)) << what << " " << s.label;
    if (const auto* j = std::get_if<JointMove>(&s.motion)) {
      EXPECT_NEAR(j->duration(), s.duration, 1e-12);
    }
    if (const auto* l = std::get_if<LinearMove>(&s.motion)) {
      EXPECT_NEAR(l->duration(), s.duration, 1e-12);
    }
    if (const auto* g = std::get_if<GripperStroke>(&s.motion)) {
      EXPECT_NEAR(g->duration, s.duration, 1e-12);
    }
  }
}

TEST(CellMotion, SingleGraspSteps) {
  const CellMotion& motion = test::designMotion();
  const TableState state = oneItem(cupAt(0.1, 0.05));
  const Grasp grasp = makeSingleGrasp(state, ItemLocation{0, 0}, 0.5, defaultPlanningModel());
  const MotionPlan plan = feasible(motion.expand(Action{grasp}, state));
  EXPECT_THAT(labels(plan),
              ElementsAre("approach", "descend", "close", "lift", "to bin", "release"));
  expectWellFormed(plan, motion, "single grasp");
  EXPECT_EQ(plan.bin_trips, 1);
  ASSERT_EQ(plan.steps.size(), 6u);
  EXPECT_TRUE(std::holds_alternative<JointMove>(plan.steps[0].motion));
  EXPECT_TRUE(std::holds_alternative<LinearMove>(plan.steps[1].motion));
  EXPECT_TRUE(std::holds_alternative<GripperStroke>(plan.steps[2].motion));
  EXPECT_TRUE(std::holds_alternative<LinearMove>(plan.steps[3].motion));
  EXPECT_TRUE(std::holds_alternative<JointMove>(plan.steps[4].motion));
  EXPECT_TRUE(std::holds_alternative<GripperStroke>(plan.steps[5].motion));
  for (const MotionStep& s : plan.steps) EXPECT_GT(s.duration, 0.0) << s.label;

  // The tool is 0.10 above the grasp point after the approach and at it after the descent.
  const Vec3& p = grasp.pose.point;
  const RobotModel& robot = motion.robot();
  const Eigen::Isometry3d above =
      topDownToolPose(Eigen::Vector3d(p.x, p.y, p.z + 0.10), grasp.pose.theta);
  const Eigen::Isometry3d at = topDownToolPose(Eigen::Vector3d(p.x, p.y, p.z), grasp.pose.theta);
  EXPECT_LT(test::positionDistance(toolPose(robot, plan.steps[0].end), above), 1e-9);
  EXPECT_LT(test::positionDistance(toolPose(robot, plan.steps[1].end), at), 1e-9);
  EXPECT_LT(test::rotationDistance(toolPose(robot, plan.steps[1].end).linear(), at.linear()), 1e-9);
  EXPECT_LT(test::positionDistance(toolPose(robot, plan.steps[3].end), above), 1e-9);
  EXPECT_NEAR(p.z, 0.075, 1e-12);  // a cup's rim grasp height
  // Straight moves of 0.10 m: d / v + v / a at movel's defaults.
  EXPECT_NEAR(plan.steps[1].duration, 0.1 / 0.25 + 0.25 / 1.2, 1e-9);
  EXPECT_NEAR(plan.steps[3].duration, 0.1 / 0.25 + 0.25 / 1.2, 1e-9);
  // The arm stays in the home configuration throughout.
  for (const MotionStep& s : plan.steps)
    EXPECT_EQ(branchOf(robot, s.end), motion.branch()) << s.label;

  // The fingers close from the full stroke onto the cup's two walls, and open again at the bin.
  const auto& close = std::get<GripperStroke>(plan.steps[2].motion);
  const auto& release = std::get<GripperStroke>(plan.steps[5].motion);
  const double walls = 2 * defaultCell().tableware.cups[0].wall;
  EXPECT_NEAR(close.from_width, 0.085, 1e-12);
  EXPECT_NEAR(close.to_width, walls, 1e-12);
  EXPECT_NEAR(close.duration, (0.085 - walls) / 0.15 + 0.10, 1e-12);
  EXPECT_NEAR(release.from_width, walls, 1e-12);
  EXPECT_NEAR(release.to_width, 0.085, 1e-12);
  EXPECT_NEAR(motion.gripperSeconds(0.085, walls), close.duration, 1e-12);
  // Closing and releasing leave the arm where it was.
  EXPECT_EQ(plan.steps[2].end, plan.steps[1].end);
  EXPECT_EQ(plan.steps[5].end, plan.steps[4].end);
}

TEST(CellMotion, UtensilGraspIsFeasible) {
  const TableState state =
      oneItem(Item{"fork-1", Kind::Utensil, UtensilVariant::Fork, -0.3, 0.25, 0.4});
  const Grasp grasp = makeSingleGrasp(state, ItemLocation{0, 0}, 0.0, defaultPlanningModel());
  EXPECT_NEAR(grasp.pose.point.z, 0.015, 1e-12);
  const MotionPlan plan = feasible(test::designMotion().expand(Action{grasp}, state));
  expectWellFormed(plan, test::designMotion(), "utensil grasp");
  EXPECT_EQ(plan.bin_trips, 1);
}

TEST(CellMotion, UnreachableGraspIsInfeasibleWithTheStepNamed) {
  const TableState state = oneItem(cupAt(0.1, 0.05));
  const Grasp far{{"cup-1"}, GraspPose{{2.0, 0.0, 0.075}, 0.0}};
  const Result<MotionPlan> plan = test::designMotion().expand(Action{far}, state);
  EXPECT_FALSE(plan.ok());
  EXPECT_THAT(plan.reason, StartsWith("approach"));
  EXPECT_THAT(plan.reason, HasSubstr("unreachable"));
}

TEST(CellMotion, StackGraspFromTheStackPolicy) {
  const CellMotion& motion = test::designMotion();
  const auto policy = makePolicy("stack");
  bool found = false;
  for (std::uint64_t seed = 1; seed <= 20 && !found; ++seed) {
    const TableState scene = generateScene(Tier::One, seed);
    Rng rng(seed);
    const Decision decision = policy->decide(scene, rng);
    if (!std::holds_alternative<StackGrasp>(decision.action)) continue;
    found = true;
    const MotionPlan plan = feasible(motion.expand(decision.action, scene));
    expectWellFormed(plan, motion, describe(decision.action));
    EXPECT_EQ(plan.bin_trips, 1);
    EXPECT_THAT(labels(plan), ElementsAre("approach", "descend", "close", "lift", "carry", "place",
                                          "release", "retreat", "approach", "descend", "close",
                                          "lift", "to bin", "release"));
  }
  EXPECT_TRUE(found) << "no stack-grasp decision on 20 Tier-1 scenes";
}

// The first decision of the policy, along nominal episodes over generated scenes, that holds an
// action of type T, with the state it was decided in.
template <typename T>
std::optional<std::pair<T, TableState>> findDecision(std::string_view policy_name, Tier tier) {
  const auto policy = makePolicy(policy_name);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    TableState state = generateScene(tier, seed);
    Rng rng(seed);
    for (int step = 0; step < 40 && !state.empty(); ++step) {
      const Decision decision = policy->decide(state, rng);
      if (const auto* a = std::get_if<T>(&decision.action))
        return std::pair<T, TableState>{*a, state};
      state = applyNominal(state, decision.action);
    }
  }
  return std::nullopt;
}

TEST(CellMotion, PullAloneReturnsHomeWithoutABinTrip) {
  const auto found = findDecision<PullGrasp>("pull", Tier::One);
  ASSERT_TRUE(found.has_value()) << "no pull-grasp decision";
  const auto& [pull_grasp, scene] = *found;
  const MotionPlan plan = feasible(test::designMotion().expand(Action{pull_grasp.pull}, scene));
  // The fingers close for the internal pull while the arm travels: a step of no time.
  EXPECT_THAT(labels(plan), ElementsAre("set fingers", "approach", "descend", "drag", "lift",
                                        "set fingers", "home"));
  EXPECT_EQ(plan.steps[0].duration, 0.0);
  expectWellFormed(plan, test::designMotion(), describe(Action{pull_grasp.pull}));
  EXPECT_EQ(plan.bin_trips, 0);
  // The drag ends at the pull's end point.
  const Vec3& end = pull_grasp.pull.end;
  EXPECT_LT((toolPose(test::designMotion().robot(), plan.steps[3].end).translation() -
             Eigen::Vector3d(end.x, end.y, end.z))
                .norm(),
            1e-9);
  // Pulled and then grasped: the pull's steps, then a grasp's.
  const MotionPlan both = feasible(test::designMotion().expand(Action{pull_grasp}, scene));
  expectWellFormed(both, test::designMotion(), describe(Action{pull_grasp}));
  EXPECT_THAT(labels(both),
              ElementsAre("set fingers", "approach", "descend", "drag", "lift", "set fingers",
                          "approach", "descend", "close", "lift", "to bin", "release"));
  EXPECT_EQ(both.bin_trips, 1);

  // The time model adds no bin delay to an action without a trip to the bin.
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = 5.0;
  const KinematicTimeModel model(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()), p);
  const MotionPlan coarse = feasible(test::designMotion().expand(Action{pull_grasp.pull}, scene));
  EXPECT_NEAR(*model.seconds(Action{pull_grasp.pull}, scene),
              p.sensing_s + p.planning_s + coarse.duration, 1e-9);
}

TEST(CellMotion, StackAloneReturnsHomeWithoutABinTrip) {
  const auto found = findDecision<StackGrasp>("stack", Tier::One);
  ASSERT_TRUE(found.has_value()) << "no stack-grasp decision";
  const auto& [stack_grasp, scene] = *found;
  const MotionPlan plan = feasible(test::designMotion().expand(Action{stack_grasp.stack}, scene));
  EXPECT_THAT(labels(plan), ElementsAre("approach", "descend", "close", "lift", "carry", "place",
                                        "release", "retreat", "home"));
  expectWellFormed(plan, test::designMotion(), describe(Action{stack_grasp.stack}));
  EXPECT_EQ(plan.bin_trips, 0);
}

TEST(CellMotion, EveryDecisionOfEveryPolicyIsFeasible) {
  const CellMotion& motion = test::designMotion();
  int expanded = 0;
  std::array<int, std::variant_size_v<Action>> kinds{};
  for (const Tier tier : allTiers()) {
    for (const std::string_view name : policyNames()) {
      const auto policy = makePolicy(name);
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        TableState state = generateScene(tier, seed);
        Rng rng(mixSeed(seed, name));
        for (int step = 0; step < 40 && !state.empty(); ++step) {
          const Decision decision = policy->decide(state, rng);
          const MotionPlan plan = feasible(motion.expand(decision.action, state));
          const std::string what = std::string(toString(tier)) + " " + std::string(name) +
                                   " seed " + std::to_string(seed) + ": " +
                                   describe(decision.action);
          expectWellFormed(plan, motion, what);
          // Every decision ends in a trip, but consolidate's stacks that build a unit for later.
          EXPECT_EQ(plan.bin_trips, finalGrasp(decision.action) ? 1 : 0) << what;
          ++expanded;
          ++kinds[decision.action.index()];
          state = applyNominal(state, decision.action);
        }
        EXPECT_TRUE(state.empty()) << toString(tier) << " " << name << " seed " << seed;
      }
    }
  }
  EXPECT_GT(expanded, 100);
  EXPECT_GT(kinds[0], 0) << "no grasp";
  EXPECT_GT(kinds[3], 0) << "no pull-grasp";
  EXPECT_GT(kinds[4], 0) << "no stack-grasp";
}

TEST(CellMotion, UnreachableBinIsRejected) {
  CellParameters cell = defaultCell();
  cell.bin.centre = Vec2{3.0, 0.0};
  EXPECT_THROW(CellMotion(defaultCellRobot(), cell), std::invalid_argument);
}

TEST(KinematicTimeModel, SecondsAreOverheadsPlusMotionPlusBinDelays) {
  const auto motion = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  const TableState state = oneItem(cupAt(-0.2, 0.1));
  const Action action{makeSingleGrasp(state, ItemLocation{0, 0}, 1.0, defaultPlanningModel())};
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = 0.0;
  const KinematicTimeModel no_delay(motion, p);
  p.bin_delay_s = 5.0;
  const KinematicTimeModel delayed(motion, p);
  const MotionPlan plan = feasible(motion->expand(action, state));
  ASSERT_EQ(plan.bin_trips, 1);
  EXPECT_EQ(no_delay.name(), "kinematic");
  EXPECT_NEAR(*no_delay.seconds(action, state), p.sensing_s + p.planning_s + plan.duration, 1e-9);
  EXPECT_NEAR(*delayed.seconds(action, state),
              p.sensing_s + p.planning_s + plan.duration + 2 * 5.0 * 1, 1e-9);
  EXPECT_NEAR(*delayed.seconds(action, state) - *no_delay.seconds(action, state), 10.0, 1e-9);
}

TEST(KinematicTimeModel, TierTwoDecisionCountsItsBinTrips) {
  const auto motion = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  const auto policy = makePolicy("stack");
  const TableState scene = generateScene(Tier::Two, 3);
  Rng rng(3);
  const Decision decision = policy->decide(scene, rng);
  KinematicTimeModel::Parameters p;
  p.sensing_s = 1.0;
  p.planning_s = 2.0;
  p.bin_delay_s = 5.0;
  const KinematicTimeModel model(motion, p);
  const MotionPlan plan = feasible(motion->expand(decision.action, scene));
  EXPECT_NEAR(*model.seconds(decision.action, scene),
              1.0 + 2.0 + plan.duration + 10.0 * plan.bin_trips, 1e-9);
}

TEST(KinematicTimeModel, RejectsBadParametersAndUnexecutableActions) {
  const auto motion = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  KinematicTimeModel::Parameters bad;
  bad.bin_delay_s = -1.0;
  EXPECT_THROW(KinematicTimeModel(motion, bad), std::invalid_argument);
  EXPECT_THROW(KinematicTimeModel(nullptr, KinematicTimeModel::Parameters{}),
               std::invalid_argument);
  const KinematicTimeModel model(motion, KinematicTimeModel::Parameters{});
  const TableState state = oneItem(cupAt(0.1, 0.05));
  const Grasp far{{"cup-1"}, GraspPose{{2.0, 0.0, 0.075}, 0.0}};
  const Result<double> seconds = model.seconds(Action{far}, state);
  EXPECT_FALSE(seconds.ok());
  EXPECT_THAT(seconds.reason, HasSubstr("approach"));
}

}  // namespace
}  // namespace busboy
