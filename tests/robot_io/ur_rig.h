// Shared by the arm driver's tests: busboy's emulator on free loopback ports and the driver's
// connection to it, with the robot brought up, and bounded waits.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <utility>

#include "emulator/ursim.h"
#include "execution/cell_motion.h"
#include "ur/ur_arm.h"
#include "ur/ur_calibration.h"
#include "ur/ur_connection.h"
#include "waits.h"

namespace busboy::test {

inline UrsimOptions emulatorOptions(double time_scale = 4.0, UrsimFaults faults = {}) {
  UrsimOptions o;
  o.ports = UrPorts{0, 0, 0, 0, 0};
  o.controller.time_scale = time_scale;
  o.faults = faults;
  return o;
}

inline UrConnectionOptions connectionTo(const Ursim& sim) {
  UrConnectionOptions o;
  o.ports = sim.ports();
  return o;
}

// Waits (at most 10 s) until `done` holds: the arm's moves take longer than eventually's 5 s.
template <typename F>
bool within10s(F&& done) {
  return eventually(std::forward<F>(done), std::chrono::seconds(10));
}

struct UrRig {
  explicit UrRig(double time_scale = 4.0, UrsimFaults faults = {})
      : sim(emulatorOptions(time_scale, faults)), connection(connectionTo(sim)) {
    const NetResult r = connection.connect();
    EXPECT_TRUE(r.ok()) << r.message;
    if (!r.ok()) return;
    model =
        std::make_unique<RobotModel>(calibratedModel(defaultCellRobot(), *connection.kinematics()));
    arm = std::make_unique<UrArm>(connection, *model);
    const DeviceResult up = connection.bringUp(std::chrono::seconds(10));
    EXPECT_TRUE(up) << up.message;
  }
  JointVector home() const { return CellMotion(defaultCellRobot(), defaultCell()).home(); }

  Ursim sim;
  UrConnection connection;
  std::unique_ptr<RobotModel> model;
  std::unique_ptr<UrArm> arm;
};

}  // namespace busboy::test
