// The simulated arm and gripper: commands checked, moves in simulated time (at once, or paced in
// control periods), stopped half-way by a stop token or stop(), faults injected at a chosen
// moment, and state() safe from another thread while a move runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>

#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "sim/simulated_devices.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const CellMotion> cellMotion() {
  static const auto m = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  return m;
}

JointVector turnedBase(double by) {
  JointVector q = cellMotion()->home();
  q[0] += by;
  return q;
}

TEST(SimulatedGripper, MustBeActivatedAndChecksItsCommands) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedGripper gripper(0.085, 0.1, clock);
  EXPECT_EQ(gripper.moveTo(0.01, 0.1, 50.0, FingerWait::UntilStopped, {}).status,
            DeviceStatus::NotReady);
  EXPECT_EQ(gripper.state().status, DeviceStatus::NotReady);
  ASSERT_TRUE(gripper.activate());
  EXPECT_EQ(gripper.moveTo(0.2, 0.1, 50.0, FingerWait::UntilStopped, {}).status,
            DeviceStatus::InvalidCommand);
  EXPECT_THAT(gripper.moveTo(-0.01, 0.1, 50.0, FingerWait::UntilStopped, {}).message,
              HasSubstr("outside 0 to 0.085 m"));
  EXPECT_EQ(gripper.moveTo(0.01, 0.0, 50.0, FingerWait::UntilStopped, {}).status,
            DeviceStatus::InvalidCommand);
  ASSERT_TRUE(gripper.moveTo(0.006, 0.1, 50.0, FingerWait::UntilStopped, {}));
  EXPECT_TRUE(gripper.state().holding());
  EXPECT_EQ(gripper.state().object, GripperObjectStatus::StoppedClosing);
  EXPECT_NEAR(clock->now(), (0.085 - 0.006) / 0.1 + 0.1, 1e-12);
  ASSERT_TRUE(gripper.moveTo(0.085, 0.1, 50.0, FingerWait::Return, {}));
  EXPECT_FALSE(gripper.state().holding());
  EXPECT_NEAR(clock->now(), (0.085 - 0.006) / 0.1 + 0.1, 1e-12);  // no time while the arm moves
}

TEST(SimulatedGripper, ClosesOnNothingWhenNothingIsThere) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedGripper gripper(0.085, 0.1, clock);
  ASSERT_TRUE(gripper.activate());
  gripper.setSomethingToGrasp(false);
  ASSERT_TRUE(gripper.moveTo(0.006, 0.1, 50.0, FingerWait::UntilStopped, {}));
  EXPECT_EQ(gripper.state().object, GripperObjectStatus::AtPosition);
  EXPECT_FALSE(gripper.state().holding());
}

TEST(SimulatedGripper, AFaultRefusesCommandsUntilReset) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedGripper gripper(0.085, 0.1, clock);
  ASSERT_TRUE(gripper.activate());
  gripper.injectFault("overcurrent");
  const DeviceResult r = gripper.moveTo(0.01, 0.1, 50.0, FingerWait::UntilStopped, {});
  EXPECT_EQ(r.status, DeviceStatus::Fault);
  EXPECT_EQ(r.message, "overcurrent");
  EXPECT_EQ(gripper.state().status, DeviceStatus::Fault);
  ASSERT_TRUE(gripper.resetFault());
  EXPECT_TRUE(gripper.moveTo(0.01, 0.1, 50.0, FingerWait::UntilStopped, {}));
}

TEST(SimulatedArm, MovesInSimulatedTimeAndRefusesWhatItCannotDo) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  ASSERT_TRUE(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}));
  EXPECT_NEAR(clock->now(), 1.0 / 1.05 + 1.05 / 1.4, 1e-12);
  const ArmState s = arm.state();
  EXPECT_EQ(s.joints, turnedBase(1.0));
  EXPECT_EQ(s.status, DeviceStatus::Ok);
  EXPECT_EQ(s.robot_mode, RobotMode::Idle);
  EXPECT_FALSE(s.moving);
  Eigen::Isometry3d far = s.tool_pose;
  far.translation().x() += 2.0;
  const DeviceResult unreachable = arm.moveLinear(far, 1.2, 0.25, {});
  EXPECT_EQ(unreachable.status, DeviceStatus::InvalidCommand);
  EXPECT_THAT(unreachable.message, HasSubstr("unreachable"));
  EXPECT_EQ(arm.moveJoints(turnedBase(1.0), 0.0, 1.0, {}).status, DeviceStatus::InvalidCommand);
  JointVector beyond = cellMotion()->home();
  beyond[1] = 7.0;
  EXPECT_THAT(arm.moveJoints(beyond, 1.4, 1.05, {}).message, HasSubstr("movej: target"));
}

TEST(SimulatedArm, TheSpeedFractionStretchesTheMove) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  EXPECT_EQ(arm.setSpeedFraction(0.0).status, DeviceStatus::InvalidCommand);
  EXPECT_EQ(arm.setSpeedFraction(1.5).status, DeviceStatus::InvalidCommand);
  ASSERT_TRUE(arm.setSpeedFraction(0.5));
  EXPECT_DOUBLE_EQ(arm.state().speed_fraction, 0.5);
  ASSERT_TRUE(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}));
  EXPECT_NEAR(clock->now(), 2.0 * (1.0 / 1.05 + 1.05 / 1.4), 1e-9);
}

TEST(SimulatedArm, AFaultStrikesPartWayThroughAMoveAndStays) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  arm.injectFault(DeviceStatus::ProtectiveStop, 0.5);
  EXPECT_EQ(arm.state().status, DeviceStatus::Ok);  // not yet
  const DeviceResult r = arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::ProtectiveStop);
  EXPECT_NEAR(clock->now(), 0.5, 1e-12);
  const ArmState s = arm.state();
  EXPECT_EQ(s.safety_mode, SafetyMode::ProtectiveStop);
  EXPECT_GT(s.joints[0], cellMotion()->home()[0]);  // stopped part-way
  EXPECT_LT(s.joints[0], turnedBase(1.0)[0]);
  EXPECT_EQ(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}).status, DeviceStatus::ProtectiveStop);
  ASSERT_TRUE(arm.resetFault());
  EXPECT_TRUE(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}));
}

TEST(SimulatedArm, AnEmergencyStopStaysUntilReleased) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  arm.injectFault(DeviceStatus::EmergencyStop);
  EXPECT_EQ(arm.state().safety_mode, SafetyMode::EmergencyStop);
  EXPECT_THAT(arm.resetFault().message, HasSubstr("still pressed"));
  arm.releaseEmergencyStop();
  EXPECT_TRUE(arm.resetFault());
  EXPECT_EQ(arm.state().status, DeviceStatus::Ok);
}

TEST(SimulatedArm, ALostConnectionShowsAsDisconnected) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  arm.injectFault(DeviceStatus::ConnectionLost);
  EXPECT_EQ(arm.state().robot_mode, RobotMode::Disconnected);
  EXPECT_EQ(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}).status, DeviceStatus::ConnectionLost);
}

// Paced to a fraction of real time, a move takes real time: stopping it from another thread
// leaves the arm part-way, and state() can be read throughout.
TEST(SimulatedArm, APacedMoveStopsWithinAControlPeriodWhenAsked) {
  auto clock = std::make_shared<SimulatedClock>(0.05);  // 20 times faster than real time
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  std::stop_source stop;
  std::atomic<bool> seen_moving{false};
  std::jthread watcher([&] {
    for (int i = 0; i < 2000 && !seen_moving; ++i) {
      if (arm.state().moving) seen_moving = true;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    stop.request_stop();
  });
  const DeviceResult r = arm.moveJoints(turnedBase(1.0), 1.4, 1.05, stop.get_token());
  watcher.join();
  EXPECT_TRUE(seen_moving);
  EXPECT_EQ(r.status, DeviceStatus::Cancelled);
  const double full = 1.0 / 1.05 + 1.05 / 1.4;
  EXPECT_LT(clock->now(), full);
  const ArmState s = arm.state();
  EXPECT_FALSE(s.moving);
  EXPECT_LT(s.joints[0], turnedBase(1.0)[0]);
  // Sent again, it finishes from where it held.
  ASSERT_TRUE(arm.moveJoints(turnedBase(1.0), 1.4, 1.05, {}));
  EXPECT_EQ(arm.state().joints, turnedBase(1.0));
}

TEST(SimulatedArm, APacedMoveTakesTheSameSimulatedTimeAsAnInstantOne) {
  auto clock = std::make_shared<SimulatedClock>(0.01);
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  ASSERT_TRUE(arm.moveJoints(turnedBase(0.3), 1.4, 1.05, {}));
  EXPECT_NEAR(clock->now(),
              JointMove(defaultCellRobot(), cellMotion()->home(), turnedBase(0.3), MotionLimits{})
                  .duration(),
              1e-9);
  EXPECT_EQ(arm.state().joints, turnedBase(0.3));
}

TEST(SimulatedArm, StopEndsTheRunningMoveOnly) {
  auto clock = std::make_shared<SimulatedClock>(0.05);
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  ASSERT_TRUE(arm.stop());  // nothing moving: the next move is not affected
  std::jthread stopper([&] {
    for (int i = 0; i < 2000 && !arm.state().moving; ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    (void)arm.stop();
  });
  EXPECT_EQ(arm.moveJoints(turnedBase(0.5), 1.4, 1.05, {}).status, DeviceStatus::Cancelled);
}

}  // namespace
}  // namespace busboy
