// The status bar's content without Qt: arm, gripper and camera, each with its connection and
// state, the robot mode and the safety mode, read from the devices at one instant; and the
// pose the Twin view draws the arm in.
#pragma once

#include <optional>
#include <string>

#include "devices/devices.h"

namespace busboy {

enum class DeviceHealth { Absent, Ok, Busy, Warning, Fault };

struct DeviceLine {
  std::string text;  // "Arm: running, moving", "Camera: timeout"
  DeviceHealth health = DeviceHealth::Absent;
};

struct DeviceReport {
  DeviceLine arm;
  DeviceLine gripper;
  DeviceLine camera;
  DeviceLine robot_mode;   // "Robot: running"
  DeviceLine safety_mode;  // "Safety: normal", "Safety: protective stop"
  // For the twin: where the arm and the fingers are (nullopt where there is no such device).
  std::optional<ArmState> arm_state;
  std::optional<GripperState> gripper_state;
};

// Reads each device once (the reads are thread-safe, devices/devices.h); null devices are shown
// as absent ("Arm: none (timed)").
DeviceReport reportDevices(Arm* arm, Gripper* gripper, Camera* camera);
// Before the first run's cell exists: every device waits for it.
DeviceReport reportBeforeFirstRun();

}  // namespace busboy
