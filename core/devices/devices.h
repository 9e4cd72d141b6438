// The devices everything above the core talks to: an arm, a gripper and an RGB-D camera. The
// twin's simulated devices and the real drivers (UR over RTDE and the dashboard, Robotiq over
// Modbus) implement these; nothing above the core knows which it has. Faults in IO come back as
// status values, never as exceptions. Units: metres, radians, seconds, newtons; poses of the
// tool centre point in the table frame.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "kinematics/ur_parameters.h"
#include "perception/rgbd_frame.h"

namespace busboy {

enum class DeviceStatus {
  Ok,
  NotConnected,    // no link to the device
  NotReady,        // connected but not activated / not powered / brakes on
  Busy,            // still executing the previous command
  InvalidCommand,  // refused: out of limits, unreachable, malformed
  ProtectiveStop,  // the arm stopped itself (collision, limit)
  Fault,           // the device reports an error
};

std::string_view toString(DeviceStatus status);

struct DeviceResult {
  DeviceStatus status = DeviceStatus::Ok;
  std::string message;  // what happened, for the log, when not Ok

  static DeviceResult ok() { return {}; }
  static DeviceResult failed(DeviceStatus s, std::string why) { return {s, std::move(why)}; }
  explicit operator bool() const { return status == DeviceStatus::Ok; }
};

class Arm {
 public:
  Arm() = default;
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;
  Arm(Arm&&) = delete;
  Arm& operator=(Arm&&) = delete;
  virtual ~Arm() = default;

  virtual JointVector joints() const = 0;
  virtual Eigen::Isometry3d toolPose() const = 0;
  // movej: joint space, acceleration rad/s^2, speed rad/s. Blocks until the move ends.
  virtual DeviceResult moveJoints(const JointVector& target, double acceleration, double speed) = 0;
  // movel: the tool centre point on a straight line, acceleration m/s^2, speed m/s.
  virtual DeviceResult moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed) = 0;
  virtual DeviceResult stop() = 0;
  virtual DeviceStatus status() const = 0;
};

class Gripper {
 public:
  Gripper() = default;
  Gripper(const Gripper&) = delete;
  Gripper& operator=(const Gripper&) = delete;
  Gripper(Gripper&&) = delete;
  Gripper& operator=(Gripper&&) = delete;
  virtual ~Gripper() = default;

  virtual DeviceResult activate() = 0;
  // Opening between the fingers, m; speed m/s; force N. With wait, blocks until the fingers stop;
  // without, returns at once (the fingers move while the arm does).
  virtual DeviceResult moveTo(double width, double speed, double force, bool wait = true) = 0;
  virtual double width() const = 0;
  // The fingers stopped on something before reaching the commanded width.
  virtual bool objectDetected() const = 0;
  virtual DeviceStatus status() const = 0;
};

class Camera {
 public:
  Camera() = default;
  Camera(const Camera&) = delete;
  Camera& operator=(const Camera&) = delete;
  Camera(Camera&&) = delete;
  Camera& operator=(Camera&&) = delete;
  virtual ~Camera() = default;

  virtual CameraIntrinsics intrinsics() const = 0;
  virtual DeviceResult capture(RgbdFrame& frame) = 0;
  virtual DeviceStatus status() const = 0;
};

}  // namespace busboy
