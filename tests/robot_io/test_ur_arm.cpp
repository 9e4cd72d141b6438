// The UR arm driver against busboy's emulator on loopback: moves end Ok only at their target,
// and each fault ends a move with its own status: a protective stop (unlocked only on request,
// and not within 5 s), an emergency stop (not until released), a program stopped on the
// controller, a dropped connection (reconnected on request), stop() from another thread.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "rtde/rtde_client.h"
#include "ur_rig.h"

namespace busboy {
namespace {

using test::UrRig;
using test::within10s;
using ::testing::HasSubstr;

JointVector nudged(JointVector q, double by) {
  q[0] += by;
  q[1] += by / 2;
  return q;
}

double furthest(const JointVector& a, const JointVector& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < kArmJoints; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(UrArm, ConnectsReadsTheCalibrationAndBringsTheRobotUp) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  EXPECT_FALSE(rig.connection.realRobot());  // the emulator says it is no real arm
  const UrParameters& truth = rig.sim.controller().robot().parameters();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    EXPECT_DOUBLE_EQ(rig.model->parameters().d[i], truth.d[i]);
    EXPECT_DOUBLE_EQ(rig.model->parameters().a[i], truth.a[i]);
  }
  const ArmState s = rig.arm->state();
  EXPECT_EQ(s.status, DeviceStatus::Ok);
  EXPECT_EQ(s.robot_mode, RobotMode::Running);
  EXPECT_LT(furthest(s.joints, rig.home()), 1e-9);
}

TEST(UrArm, AMovejEndsOkAtItsTarget) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  const JointVector target = nudged(rig.home(), 0.3);
  const DeviceResult r = rig.arm->moveJoints(target, 1.4, 1.05, {});
  ASSERT_TRUE(r) << r.message;
  EXPECT_LT(furthest(rig.arm->state().joints, target), 1e-3);
  EXPECT_GT(rig.arm->lastStartLatency(), 0.0);
}

TEST(UrArm, AMovelLandsWhereTheCalibratedRobotPutsIt) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  Eigen::Isometry3d target = rig.arm->state().tool_pose;
  target.translation() += Eigen::Vector3d(0.03, 0.05, -0.10);
  const DeviceResult r = rig.arm->moveLinear(target, 1.2, 0.25, {});
  ASSERT_TRUE(r) << r.message;
  const JointVector q = rig.arm->state().joints;
  EXPECT_LT((toolPose(*rig.model, q).translation() - target.translation()).norm(), 1e-4);
  // The nominal model would have placed the tool elsewhere: the calibration matters.
  EXPECT_GT((toolPose(defaultCellRobot(), q).translation() - target.translation()).norm(), 2e-4);
}

TEST(UrArm, AProtectiveStopEndsTheMoveAndIsUnlockedOnlyOnRequestAfterFiveSeconds) {
  UrRig rig(8.0);
  ASSERT_TRUE(rig.arm);
  ASSERT_TRUE(rig.sim.command("busboy protective_stop_move 1 0.3"));
  const DeviceResult r = rig.arm->moveJoints(nudged(rig.home(), 0.5), 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::ProtectiveStop) << r.message;
  EXPECT_THAT(r.message, HasSubstr("PROTECTIVE_STOP"));
  EXPECT_EQ(rig.arm->state().status, DeviceStatus::ProtectiveStop);
  // It stays stopped by itself; a move is refused; an unlock at once is refused by the controller.
  EXPECT_EQ(rig.arm->moveJoints(rig.home(), 1.4, 1.05, {}).status, DeviceStatus::ProtectiveStop);
  const DeviceResult early = rig.arm->resetFault();
  EXPECT_EQ(early.status, DeviceStatus::ProtectiveStop);
  EXPECT_THAT(early.message, HasSubstr("only 5 s after"));
  ASSERT_TRUE(within10s([&] { return bool(rig.arm->resetFault()); }));
  EXPECT_EQ(rig.arm->state().status, DeviceStatus::Ok);
  EXPECT_TRUE(rig.arm->moveJoints(rig.home(), 1.4, 1.05, {}));
}

TEST(UrArm, AnEmergencyStopHoldsUntilReleased) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  std::jthread press([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    (void)rig.sim.command("busboy emergency_stop");
  });
  const DeviceResult r = rig.arm->moveJoints(nudged(rig.home(), 1.0), 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::EmergencyStop) << r.message;
  press.join();
  const DeviceResult pressed = rig.arm->resetFault();
  EXPECT_EQ(pressed.status, DeviceStatus::EmergencyStop);
  EXPECT_THAT(pressed.message, HasSubstr("release the emergency stop"));
  ASSERT_TRUE(rig.sim.command("busboy release_emergency_stop"));
  ASSERT_TRUE(within10s([&] { return rig.arm->state().safety_mode != SafetyMode::EmergencyStop; }));
  const DeviceResult released = rig.arm->resetFault();  // brakes released again
  ASSERT_TRUE(released) << released.message;
  EXPECT_TRUE(rig.arm->moveJoints(rig.home(), 1.4, 1.05, {}));
}

TEST(UrArm, StopFromAnotherThreadCancelsTheMove) {
  UrRig rig(1.0);
  ASSERT_TRUE(rig.arm);
  const JointVector target = nudged(rig.home(), 1.0);
  std::jthread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    (void)rig.arm->stop();
  });
  const DeviceResult r = rig.arm->moveJoints(target, 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::Cancelled) << r.message;
  stopper.join();
  ASSERT_TRUE(within10s([&] { return !rig.sim.controller().snapshot().program_running; }));
  EXPECT_GT(furthest(rig.arm->state().joints, target), 0.05);  // it stopped on the way
}

TEST(UrArm, AProgramStoppedOnTheControllerIsAFault) {
  UrRig rig(1.0);
  ASSERT_TRUE(rig.arm);
  std::jthread pendant([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    (void)rig.sim.command("busboy stop_program");
  });
  const DeviceResult r = rig.arm->moveJoints(nudged(rig.home(), 1.0), 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::Fault) << r.message;
  EXPECT_THAT(r.message, HasSubstr("stopped on the controller"));
}

TEST(UrArm, ADroppedConnectionIsLostAndReconnectedOnlyOnRequest) {
  UrRig rig(1.0);
  ASSERT_TRUE(rig.arm);
  std::jthread cable([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    rig.sim.dropConnections();
  });
  const DeviceResult r = rig.arm->moveJoints(nudged(rig.home(), 1.0), 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::ConnectionLost) << r.message;
  cable.join();
  EXPECT_EQ(rig.arm->state().status, DeviceStatus::ConnectionLost);
  const DeviceResult again = rig.arm->resetFault();
  ASSERT_TRUE(again) << again.message;
  EXPECT_TRUE(rig.arm->moveJoints(rig.home(), 1.4, 1.05, {}));
}

TEST(UrArm, TheSpeedSliderSlowsTheMoveOnTheControllersClock) {
  UrRig rig(8.0);
  ASSERT_TRUE(rig.arm);
  const auto timed = [&](const JointVector& to) {
    const double t0 = rig.sim.controller().snapshot().time;
    EXPECT_TRUE(rig.arm->moveJoints(to, 1.4, 1.05, {}));
    return rig.sim.controller().snapshot().time - t0;
  };
  const double full = timed(nudged(rig.home(), 0.6));
  ASSERT_TRUE(rig.arm->setSpeedFraction(0.3));
  ASSERT_TRUE(within10s([&] { return std::abs(rig.arm->state().speed_fraction - 0.3) < 1e-9; }));
  const double slow = timed(rig.home());
  EXPECT_GT(slow, 2.5 * full);  // simulated seconds: 1 / 0.3 of the time, less the fixed overheads
}

TEST(UrArm, ATargetOutsideTheLimitsIsRefusedBeforeAnythingIsSent) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  const std::int32_t sent = rig.arm->movesSent();
  JointVector q = rig.home();
  q[2] = 7.0;
  const DeviceResult r = rig.arm->moveJoints(q, 1.4, 1.05, {});
  EXPECT_EQ(r.status, DeviceStatus::InvalidCommand);
  EXPECT_THAT(r.message, HasSubstr("joint 3"));
  EXPECT_EQ(rig.arm->movesSent(), sent);
}

TEST(UrArm, AProgramTheControllerCannotRunGetsARuntimeException) {
  UrRig rig;
  ASSERT_TRUE(rig.arm);
  ASSERT_TRUE(rig.connection.sendScript("def p():\n  explode(3)\nend\n").ok());
  std::vector<KeyMessage> got;
  ASSERT_TRUE(within10s([&] {
    for (KeyMessage& m : rig.connection.takeMessages()) got.push_back(m);
    for (const KeyMessage& m : got)
      if (m.title == "RUNTIME_EXCEPTION") return true;
    return false;
  }));
  bool named = false;
  for (const KeyMessage& m : got)
    named = named || m.text.find("name 'explode' is not defined") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(UrCalibration, AnImplausibleCalibrationIsRefusedByName) {
  KinematicsInfo k;
  const UrParameters p = ur5Parameters();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    k.dh_a[i] = p.a[i];
    k.dh_d[i] = p.d[i];
    k.dh_alpha[i] = p.alpha[i];
  }
  k.dh_d[0] = 0.1625;  // a UR5e's
  try {
    (void)calibratedModel(defaultCellRobot(), k);
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("d1 = 0.162500 m, more than 5 mm from the ur5's nominal"));
  }
}

TEST(UrCalibration, TheReportSaysHowFarTheNominalModelIsOff) {
  EmulatedController controller;
  const RobotModel calibrated = calibratedModel(defaultCellRobot(), controller.kinematics());
  const CalibrationReport r =
      compareCalibration(defaultCellRobot(), calibrated, controller.kinematics());
  EXPECT_NEAR(r.largest_a_offset, 0.00085, 1e-9);
  EXPECT_NEAR(r.largest_d_offset, 0.00042, 1e-9);
  EXPECT_GT(r.tool_error_mean, 1e-4);
  EXPECT_GE(r.tool_error_max, r.tool_error_mean);
  EXPECT_FALSE(r.twists_kept_nominal);
  EXPECT_THAT(r.summary, HasSubstr("mm (worst)"));
}

}  // namespace
}  // namespace busboy
