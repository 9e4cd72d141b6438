// The executor: every step of an action's motion reaches the devices in order, targets are
// checked before anything moves, a device fault stops the action with the step named, an empty
// grasp is caught at the close, and the operator's control reaches the devices.
#include "execution/action_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "design_motion.h"
#include "kinematics/urdf_robot.h"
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
  ArmState state() const override {
    ArmState s;
    s.joints = q_;
    s.tool_pose = busboy::toolPose(model_, q_);
    s.status = DeviceStatus::Ok;
    return s;
  }
  DeviceResult moveJoints(const JointVector& target, double, double, std::stop_token) override {
    log.push_back("movej");
    if (fail()) return DeviceResult::failed(DeviceStatus::ProtectiveStop, "collision detected");
    q_ = target;
    return DeviceResult::ok();
  }
  DeviceResult moveLinear(const Eigen::Isometry3d& target, double, double,
                          std::stop_token) override {
    log.push_back("movel");
    if (fail()) return DeviceResult::failed(DeviceStatus::ProtectiveStop, "collision detected");
    targets.push_back(target.translation());
    return DeviceResult::ok();
  }
  DeviceResult stop() override {
    log.push_back("stop");
    return DeviceResult::ok();
  }
  DeviceResult setSpeedFraction(double) override { return DeviceResult::ok(); }
  DeviceResult resetFault() override { return DeviceResult::ok(); }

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
  DeviceResult moveTo(double w, double, double force, FingerWait wait, std::stop_token) override {
    widths.push_back(w);
    waited.push_back(wait == FingerWait::UntilStopped);
    forces.push_back(force);
    object_ = w < width_ && holds_what_it_closes_on ? GripperObjectStatus::StoppedClosing
                                                    : GripperObjectStatus::AtPosition;
    width_ = w;
    return DeviceResult::ok();
  }
  GripperState state() const override {
    GripperState s;
    s.width = width_;
    s.object = object_;
    s.active = true;
    s.status = DeviceStatus::Ok;
    return s;
  }
  DeviceResult stop() override {
    ++stops;
    return DeviceResult::ok();
  }
  DeviceResult resetFault() override { return DeviceResult::ok(); }

  std::vector<double> widths;
  std::vector<bool> waited;
  std::vector<double> forces;
  bool holds_what_it_closes_on = true;
  int stops = 0;

 private:
  double width_ = 0.085;
  GripperObjectStatus object_ = GripperObjectStatus::AtPosition;
};

TableState oneCup() {
  Item cup{"cup-1", Kind::Cup, UtensilVariant::None, 0.10, 0.05, 0.0};
  return TableState(TableSize{}, {Stack{{cup}}});
}

TEST(ActionExecutor, SendsEveryStepOfAGraspInOrder) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  RecordingGripper gripper;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  const ExecutionResult report = executor.execute(grasp, state);
  ASSERT_TRUE(report.succeeded()) << report.message;
  EXPECT_EQ(report.steps, 6);
  EXPECT_EQ(report.steps_done, 6);
  EXPECT_EQ(report.bin_trips, 1);
  EXPECT_EQ(arm.log, (std::vector<std::string>{"movej", "movel", "movel", "movej"}));
  // Descend to the grasp point, then lift above it.
  ASSERT_EQ(arm.targets.size(), 2u);
  EXPECT_NEAR(
      (arm.targets[0] - Eigen::Vector3d(grasp.pose.point.x, grasp.pose.point.y, grasp.pose.point.z))
          .norm(),
      0.0, 1e-9);
  EXPECT_NEAR(arm.targets[1].z() - arm.targets[0].z(),
              test::designMotion().clearances().approach_height, 1e-9);
  // Close on the cup's two walls, then open fully over the bin; both wait for the fingers.
  ASSERT_EQ(gripper.widths.size(), 2u);
  EXPECT_NEAR(gripper.widths[0], 0.006, 1e-9);
  EXPECT_NEAR(gripper.widths[1], 0.085, 1e-9);
  EXPECT_EQ(gripper.waited, (std::vector<bool>{true, true}));
  EXPECT_EQ(gripper.forces, (std::vector<double>{test::designMotion().gripper().force,
                                                 test::designMotion().gripper().force}));
}

TEST(ActionExecutor, SetsTheFingersForAPullWithoutWaiting) {
  // Two cups 0.3 m apart with nothing between: the pull policy drags one to the other.
  const TableState scene(TableSize{},
                         {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, -0.15, 0.0, 0.0}}},
                          Stack{{Item{"cup-2", Kind::Cup, UtensilVariant::None, 0.15, 0.0, 0.0}}}});
  Rng rng(1);
  const Decision d = makePolicy("pull")->decide(scene, rng);
  ASSERT_TRUE(std::holds_alternative<PullGrasp>(d.action)) << describe(d.action);
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  RecordingGripper gripper;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  const ExecutionResult report = executor.execute(d.action, scene);
  ASSERT_TRUE(report.succeeded()) << report.message;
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
  // A camera hung low makes the workspace (derived from the cell) end below the lift.
  CellParameters low = defaultCell();
  low.camera_height = 0.25;
  const CellMotion cramped(defaultCellRobot(), low);
  EXPECT_NEAR(cramped.workspace().z_max, 0.15, 1e-12);
  RecordingArm arm(cramped.robot(), cramped.home());
  RecordingGripper gripper;
  ActionExecutor executor(cramped, arm, gripper);
  const ExecutionResult report = executor.execute(grasp, state);
  EXPECT_FALSE(report.succeeded());
  EXPECT_EQ(report.status, ExecutionStatus::Failed);
  EXPECT_THAT(report.message, HasSubstr("outside the workspace"));
  EXPECT_EQ(report.steps_done, 0);
  EXPECT_TRUE(arm.log.empty());
  EXPECT_TRUE(gripper.widths.empty());
}

TEST(ActionExecutor, StopsAtADeviceFaultAndNamesTheStep) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  arm.fail_at = 1;  // the descent
  RecordingGripper gripper;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  const ExecutionResult report = executor.execute(grasp, state);
  EXPECT_EQ(report.status, ExecutionStatus::Aborted);
  ASSERT_TRUE(report.fault.has_value());
  EXPECT_EQ(report.fault->device, "arm");
  EXPECT_EQ(report.fault->status, DeviceStatus::ProtectiveStop);
  EXPECT_EQ(report.step, "descend");
  EXPECT_EQ(report.stopped_at, 1);
  EXPECT_THAT(report.message, HasSubstr("descend"));
  EXPECT_THAT(report.message, HasSubstr("arm: protective stop: collision detected"));
  EXPECT_EQ(report.steps_done, 1);
  // Both devices are stopped; the gripper holds what it has.
  EXPECT_EQ(arm.log.back(), "stop");
  EXPECT_EQ(gripper.stops, 1);
  EXPECT_TRUE(gripper.widths.empty());
}

TEST(ActionExecutor, AnEmptyGraspFailsAtOnceAndGoesBackUp) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  RecordingGripper gripper;
  gripper.holds_what_it_closes_on = false;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  const ExecutionResult report = executor.execute(grasp, state);
  EXPECT_EQ(report.status, ExecutionStatus::Failed);
  EXPECT_TRUE(report.empty_grasp);
  EXPECT_EQ(report.step, "close");
  EXPECT_THAT(report.message, HasSubstr("empty grasp"));
  EXPECT_EQ(report.bin_trips, 0);
  // approach, descend, then back up above the cup with the fingers open: never to the bin.
  EXPECT_EQ(arm.log, (std::vector<std::string>{"movej", "movel", "movel"}));
  ASSERT_EQ(arm.targets.size(), 2u);
  EXPECT_NEAR(arm.targets[1].z() - arm.targets[0].z(),
              test::designMotion().clearances().approach_height, 1e-9);
  EXPECT_NEAR(gripper.widths.back(), test::designMotion().gripper().stroke, 1e-12);
}

TEST(ActionExecutor, CallsBackAfterEveryStep) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  RecordingGripper gripper;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  std::vector<std::string> labels;
  const ExecutionResult report =
      executor.execute(grasp, state, nullptr, [&](const StepProgress& p) {
        EXPECT_EQ(p.index, static_cast<int>(labels.size()));
        EXPECT_EQ(p.count, 6);
        labels.push_back(p.step->label);
      });
  ASSERT_TRUE(report.succeeded()) << report.message;
  EXPECT_EQ(labels, (std::vector<std::string>{"approach", "descend", "close", "lift", "to bin",
                                              "release"}));
}

TEST(ActionExecutor, AnAbortBeforeTheFirstCommandSendsNothing) {
  const TableState state = oneCup();
  const Grasp grasp = makeSingleGrasp(state, {0, 0}, 0.3, defaultPlanningModel());
  RecordingArm arm(test::designMotion().robot(), test::designMotion().home());
  RecordingGripper gripper;
  ActionExecutor executor(test::designMotion(), arm, gripper);
  ExecutionControl control;
  control.abort();
  const ExecutionResult report = executor.execute(grasp, state, &control);
  EXPECT_EQ(report.status, ExecutionStatus::Cancelled);
  EXPECT_EQ(report.steps_done, 0);
  EXPECT_EQ(report.step, "approach");
  EXPECT_EQ(arm.log, (std::vector<std::string>{"stop"}));
}

}  // namespace
}  // namespace busboy
