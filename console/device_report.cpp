#include "device_report.h"

namespace busboy {
namespace {

DeviceHealth healthOf(DeviceStatus s) {
  if (s == DeviceStatus::Ok) return DeviceHealth::Ok;
  if (s == DeviceStatus::Busy) return DeviceHealth::Busy;
  if (isFault(s)) return DeviceHealth::Fault;
  return DeviceHealth::Warning;
}

DeviceLine line(const char* device, DeviceStatus status, const std::string& detail) {
  std::string text = std::string(device) + ": " + std::string(toString(status));
  if (!detail.empty()) text += ", " + detail;
  return DeviceLine{std::move(text), healthOf(status)};
}

// Every device absent, each line saying why.
DeviceReport absent(const char* arm, const char* gripper, const char* camera) {
  DeviceReport r;
  r.arm = {arm, DeviceHealth::Absent};
  r.gripper = {gripper, DeviceHealth::Absent};
  r.camera = {camera, DeviceHealth::Absent};
  r.robot_mode = {"Robot: -", DeviceHealth::Absent};
  r.safety_mode = {"Safety: -", DeviceHealth::Absent};
  return r;
}

}  // namespace

DeviceReport reportDevices(Arm* arm, Gripper* gripper, Camera* camera) {
  DeviceReport r =
      absent("Arm: none (actions timed)", "Gripper: none", "Camera: none (the truth is seen)");
  if (arm) {
    const ArmState s = arm->state();
    r.arm = line("Arm", s.status, s.moving ? "moving" : "still");
    r.robot_mode = {"Robot: " + std::string(toString(s.robot_mode)),
                    s.robot_mode == RobotMode::Running ? DeviceHealth::Ok : DeviceHealth::Warning};
    r.safety_mode = {"Safety: " + std::string(toString(s.safety_mode)),
                     s.safety_mode == SafetyMode::Normal    ? DeviceHealth::Ok
                     : s.safety_mode == SafetyMode::Reduced ? DeviceHealth::Warning
                                                            : DeviceHealth::Fault};
    r.arm_state = s;
  }
  if (gripper) {
    const GripperState s = gripper->state();
    std::string detail = s.active ? std::string(toString(s.object)) : "not activated";
    if (!s.fault.empty()) detail += ": " + s.fault;
    r.gripper = line("Gripper", s.status, detail);
    r.gripper_state = s;
  }
  if (camera) r.camera = line("Camera", camera->status(), "");
  return r;
}

DeviceReport reportBeforeFirstRun() {
  return absent("Arm: connects when a run starts", "Gripper: connects when a run starts",
                "Camera: connects when a run starts");
}

}  // namespace busboy
