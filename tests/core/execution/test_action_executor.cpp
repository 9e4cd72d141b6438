// The executor: every step of an action's motion reaches the devices in order, targets are
// checked before anything moves, and a device fault stops the action with the step named.
#include "execution/action_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planning/grasp_candidates.h"
#include "planning/policy.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

// Records what it is told and does it at once; can be set to fail the n-th command.
class RecordingArm final : public Arm {
 public:
  explicit RecordingArm(const RobotModel& model, JointVector start) : model_(model), q_(start) {}
  JointVector joints() const override { return q_; }
  Eigen::Isometry3d toolPose() const override { return busboy::toolPose(model_, q_); }
  DeviceResult moveJoints(const JointVector& target, double, double) override {
    log.push_back("movej");
    if (fail()) return DeviceResult::failed(DeviceStatus::ProtectiveStop, "collision detected");
    q_ = target;
    return DeviceResult::ok();
  }
  DeviceResult moveLinear(const Eigen::Isometry3d& target, double, double) override {
    log.push_back("movel");
    if (fail()) return DeviceResult::failed(DeviceStatus::ProtectiveStop, "collision detected");
    targets.push_back(target.translation());
    return DeviceResult::ok();
  }
  DeviceResult stop() override {
    log.push_back("stop");
    return DeviceResult::ok();
  }
  DeviceStatus status() const override { return DeviceStatus::Ok; }

  std::vector<std::string> log;
  std::vector<Eigen::Vector3d> targets;
  int fail_at = -1;

 private:
  bool fail() { return static_cast<int>(log.size()) - 1 == fail_at; }
  const RobotModel& model_;
  JointVector q_;
};

class RecordingGripper final : public Gripper {
 public:
  DeviceResult activate() override { return DeviceResult::ok(); }
  DeviceResult moveTo(double w, double, double force, bool wait) override {
    widths.push_back(w);
    waited.push_back(wait);
    forces.push_back(force);
    width_ = w;
    return DeviceResult::ok();
  }
  double width() const override { return width_; }
  bool objectDetected() const override { return false; }
  DeviceStatus status() const override { return DeviceStatus::Ok; }

  std::vector<double> widths;
  std::vector<bool> waited;
  std::vector<double> forces;

 private:
  double width_ = 0.085;
};

const CellMotion& motion() {
  static const CellMotion m(defaultCellRobot(), defaultCell());
  return m;
}

TableState oneCup() {
  Item cup{"cup-1", Kind::Cup, UtensilVariant::None, 0.10, 0.05, 0.0};
  return TableState(TableSize{}, {Stack{{cup}}});
}

TEST(ActionExecutor, SendsEveryStepOfAGraspInOrder) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(motion().robot(), motion().home());
  RecordingGripper gripper;
  ActionExecutor executor(motion(), arm, gripper);
  const ExecutionReport report = executor.execute(grasp, state);
  ASSERT_TRUE(report.completed) << report.failure;
  EXPECT_EQ(report.steps, 6);
  EXPECT_EQ(report.steps_sent, 6);
  EXPECT_EQ(report.bin_trips, 1);
  EXPECT_EQ(arm.log, (std::vector<std::string>{"movej", "movel", "movel", "movej"}));
  // Descend to the grasp point, then lift above it.
  ASSERT_EQ(arm.targets.size(), 2u);
  EXPECT_NEAR((arm.targets[0] - Eigen::Vector3d(grasp.pose.point.x, grasp.pose.point.y, grasp.pose.point.z)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(arm.targets[1].z() - arm.targets[0].z(), motion().clearances().approach_height, 1e-9);
  // Close on the cup's two walls, then open fully over the bin; both wait for the fingers.
  ASSERT_EQ(gripper.widths.size(), 2u);
  EXPECT_NEAR(gripper.widths[0], 0.006, 1e-9);
  EXPECT_NEAR(gripper.widths[1], 0.085, 1e-9);
  EXPECT_EQ(gripper.waited, (std::vector<bool>{true, true}));
}

TEST(ActionExecutor, SetsTheFingersForAPullWithoutWaiting) {
  // Two cups 0.3 m apart with nothing between: the pull policy drags one to the other.
  const TableState scene(TableSize{}, {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, -0.15, 0.0, 0.0}}},
                                       Stack{{Item{"cup-2", Kind::Cup, UtensilVariant::None, 0.15, 0.0, 0.0}}}});
  Rng rng(1);
  const Decision d = makePolicy("pull")->decide(scene, rng);
  ASSERT_TRUE(std::holds_alternative<PullGrasp>(d.action)) << describe(d.action);
  RecordingArm arm(motion().robot(), motion().home());
  RecordingGripper gripper;
  ActionExecutor executor(motion(), arm, gripper);
  const ExecutionReport report = executor.execute(d.action, scene);
  ASSERT_TRUE(report.completed) << report.failure;
  // Closed for the internal pull on the way there; opened for the grasp on the way there.
  ASSERT_GE(gripper.waited.size(), 4u);
  EXPECT_FALSE(gripper.waited[0]);
  EXPECT_NEAR(gripper.widths[0], 0.0, 1e-12);
  EXPECT_FALSE(gripper.waited[1]);
  EXPECT_NEAR(gripper.widths[1], 0.085, 1e-12);
}

TEST(ActionExecutor, RefusesATargetOutsideTheWorkspaceBeforeMoving) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(motion().robot(), motion().home());
  RecordingGripper gripper;
  Workspace tight;
  tight.z_max = 0.12;  // the lift above the cup goes higher than this
  ActionExecutor executor(motion(), arm, gripper, tight);
  const ExecutionReport report = executor.execute(grasp, state);
  EXPECT_FALSE(report.completed);
  EXPECT_EQ(report.status, DeviceStatus::InvalidCommand);
  EXPECT_THAT(report.failure, HasSubstr("outside the workspace"));
  EXPECT_TRUE(arm.log.empty());
  EXPECT_TRUE(gripper.widths.empty());
}

TEST(ActionExecutor, StopsAtADeviceFaultAndNamesTheStep) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(motion().robot(), motion().home());
  arm.fail_at = 1;  // the descent
  RecordingGripper gripper;
  ActionExecutor executor(motion(), arm, gripper);
  const ExecutionReport report = executor.execute(grasp, state);
  EXPECT_FALSE(report.completed);
  EXPECT_EQ(report.status, DeviceStatus::ProtectiveStop);
  EXPECT_THAT(report.failure, HasSubstr("descend"));
  EXPECT_THAT(report.failure, HasSubstr("collision detected"));
  EXPECT_EQ(report.steps_sent, 1);
  EXPECT_EQ(arm.log.back(), "stop");
  EXPECT_TRUE(gripper.widths.empty());
}

}  // namespace
}  // namespace busboy
