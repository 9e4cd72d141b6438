// The console's smaller pieces of logic: the twin's orbit camera, the log's filter, the device
// report of the status bar.
#include <gtest/gtest.h>

#include <cmath>

#include "device_report.h"
#include "log_book.h"
#include "orbit_view.h"
#include "sim/simulated_devices.h"

namespace busboy {
namespace {

TEST(OrbitView, TheCameraPresetSeesTheTableAsTheD455Does) {
  const OrbitView v(ViewPreset::Camera);
  const CameraIntrinsics k;
  // A point on the table projects where the real overhead camera puts it (up to the tiny tilt
  // that keeps the up vector defined), image up being +y.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.3, 0.2, 0.0),
                                   Eigen::Vector3d(-0.3, -0.25, 0.05)}) {
    const Eigen::Vector2d want = *projectToPixel(k, overheadCameraPose(), p);
    const Eigen::Vector2d got = *v.project(p, k.width, k.height);
    EXPECT_NEAR(got.x() - k.width / 2.0, want.x() - k.cx, 8.0) << p.transpose();
    EXPECT_NEAR(got.y() - k.height / 2.0, want.y() - k.cy, 8.0) << p.transpose();
  }
}

TEST(OrbitView, OrbitPanAndZoomMoveTheEyeAsTheMouseSays) {
  OrbitView v(ViewPreset::Overview);
  const double d0 = v.distance();
  v.zoom(2.0);
  EXPECT_LT(v.distance(), d0);
  v.zoom(-100.0);
  EXPECT_DOUBLE_EQ(v.distance(), 8.0);  // clamped
  const double yaw = v.yaw();
  v.orbit(100.0, 0.0);
  EXPECT_NEAR(std::remainder(yaw - v.yaw(), 2.0 * M_PI), 0.8, 1e-9);
  v.orbit(0.0, 1e6);
  EXPECT_LT(v.pitch(), M_PI / 2.0);  // never past straight down
  const Eigen::Vector3d target = v.target();
  const Eigen::Vector2d before = *v.project(target, 800, 600);
  v.pan(50.0, 0.0, 600);
  const Eigen::Vector2d after = *v.project(target, 800, 600);
  EXPECT_NEAR(after.x() - before.x(), 50.0, 1.0);  // the scene follows the mouse
  EXPECT_NEAR(after.y() - before.y(), 0.0, 1.0);
  EXPECT_FALSE(
      v.project(v.eye() + (v.eye() - v.target()), 800, 600).has_value());  // behind the eye
  EXPECT_EQ(parseViewPreset("side"), ViewPreset::Side);
  EXPECT_FALSE(parseViewPreset("top").has_value());
}

TEST(LogBook, FiltersBySeverityAndTextAndForgetsTheOldestPastItsCapacity) {
  LogBook book(3);
  book.add({"10:00:00.000", LogLevel::Info, "run started"});
  book.add({"10:00:01.000", LogLevel::Warning, "Camera: timeout"});
  book.add({"10:00:02.000", LogLevel::Error, "arm: protective stop"});
  EXPECT_EQ(book.filter(LogLevel::Warning, "").size(), 2u);
  EXPECT_EQ(book.filter(LogLevel::Debug, "CAMERA").size(), 1u);
  EXPECT_EQ(book.text(book.filter(LogLevel::Error, "")),
            "10:00:02.000  ERROR  arm: protective stop\n");
  book.add({"10:00:03.000", LogLevel::Info, "resumed"});
  EXPECT_EQ(book.size(), 3u);
  EXPECT_EQ(book.dropped(), 1u);
  EXPECT_EQ(book.at(0).text, "Camera: timeout");
  EXPECT_THROW(LogBook(0), std::exception);
}

TEST(DeviceReport, ShowsEachDeviceAndRaisesAProtectiveStop) {
  const DeviceReport none = reportDevices(nullptr, nullptr, nullptr);
  EXPECT_EQ(none.arm.health, DeviceHealth::Absent);
  EXPECT_FALSE(none.arm_state.has_value());
  EXPECT_EQ(reportBeforeFirstRun().camera.text, "Camera: connects when a run starts");
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), JointVector{0.0, -1.5, 1.5, -1.57, -1.57, 0.0}, clock);
  SimulatedGripper gripper(defaultCell().gripper.max_opening, 0.1, clock);
  gripper.activate();
  const DeviceReport ok = reportDevices(&arm, &gripper, nullptr);
  EXPECT_EQ(ok.arm.health, DeviceHealth::Ok);
  EXPECT_EQ(ok.safety_mode.text, "Safety: normal");
  EXPECT_TRUE(ok.arm_state.has_value());
  EXPECT_TRUE(ok.gripper_state.has_value());
  arm.injectFault(DeviceStatus::ProtectiveStop);
  const DeviceReport stopped = reportDevices(&arm, &gripper, nullptr);
  EXPECT_EQ(stopped.arm.health, DeviceHealth::Fault);
  EXPECT_EQ(stopped.safety_mode.health, DeviceHealth::Fault);
  EXPECT_NE(stopped.safety_mode.text.find("protective"), std::string::npos)
      << stopped.safety_mode.text;
}

}  // namespace
}  // namespace busboy
