// The devices everything above the core talks to: an arm, a gripper and an RGB-D camera. The
// simulated devices (sim/simulated_devices.h) and the real drivers (UR over RTDE and the
// dashboard, Robotiq over its socket or Modbus) implement these; nothing above the core knows
// which it has. Faults in IO come back as status values, never as exceptions. Units: metres,
// radians, seconds, newtons; poses of the tool centre point in the table frame.
//
// Threading contract, for every device:
//  - One thread at a time commands motion (moveJoints, moveLinear, moveTo, activate,
//    resetFault); a command blocks until it ends.
//  - state(), stop() and setSpeedFraction() are safe from any thread at any time, also while a
//    command runs on another thread. state() is one consistent snapshot, never a mix of reads.
//  - A command given a stop token ends with Cancelled soon after a stop is requested on it (the
//    arm within one control period, decelerating and holding where it is). stop() does the
//    same for whatever command runs.
#pragma once

#include <chrono>
#include <stop_token>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "model/camera_frame.h"
#include "model/joints.h"

namespace busboy {

// The clock of every device timestamp: monotonic, so ages and timeouts never jump.
using DeviceClock = std::chrono::steady_clock;

enum class DeviceStatus {
  Ok,
  NotConnected,    // no link to the device yet
  NotReady,        // connected but not activated / not powered / brakes on
  Busy,            // still executing the previous command
  InvalidCommand,  // refused: out of limits, unreachable, malformed
  Cancelled,       // stopped on request (stop() or the command's stop token)
  Timeout,         // no answer in the time allowed
  ConnectionLost,  // the link broke while connected
  ProtectiveStop,  // the arm stopped itself (collision, limit); cleared by an unlock
  EmergencyStop,   // an emergency stop button is pressed; cleared only by releasing it
  Fault,           // the device reports an error of its own
};

std::string_view toString(DeviceStatus status);
// A status that needs the operator: the device stopped by itself or cannot be reached.
bool isFault(DeviceStatus status);

struct DeviceResult {
  DeviceStatus status = DeviceStatus::Ok;
  std::string message;  // what happened, for the log, when not Ok

  static DeviceResult ok() { return {}; }
  static DeviceResult failed(DeviceStatus s, std::string why) { return {s, std::move(why)}; }
  explicit operator bool() const { return status == DeviceStatus::Ok; }
};

// A device that stopped a run: which one, its status and what it said.
struct DeviceFault {
  std::string device;  // "arm", "gripper", "camera"
  DeviceStatus status = DeviceStatus::Fault;
  std::string message;
  // "arm: protective stop: <message>"
  std::string describe() const;
};

// The controller's modes, as a UR controller reports them (robot mode and safety mode).
enum class RobotMode { Disconnected, Booting, PowerOff, Idle, Running };
enum class SafetyMode { Normal, Reduced, ProtectiveStop, SafeguardStop, EmergencyStop, Fault };
std::string_view toString(RobotMode mode);
std::string_view toString(SafetyMode mode);

// One snapshot of the arm.
struct ArmState {
  JointVector joints{};                                         // rad
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();  // tool centre point, table frame
  RobotMode robot_mode = RobotMode::Disconnected;
  SafetyMode safety_mode = SafetyMode::Normal;
  double speed_fraction = 1.0;  // the speed slider, (0, 1]
  bool moving = false;
  DeviceStatus status = DeviceStatus::NotConnected;  // Ok when it takes commands
  DeviceClock::time_point stamp{};
};

class Arm {
 public:
  Arm() = default;
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;
  Arm(Arm&&) = delete;
  Arm& operator=(Arm&&) = delete;
  virtual ~Arm() = default;

  virtual ArmState state() const = 0;
  // movej: joint space, acceleration rad/s^2, speed rad/s (before the speed fraction).
  virtual DeviceResult moveJoints(const JointVector& target, double acceleration, double speed,
                                  std::stop_token stop) = 0;
  // movel: the tool centre point on a straight line, acceleration m/s^2, speed m/s.
  virtual DeviceResult moveLinear(const Eigen::Isometry3d& target, double acceleration,
                                  double speed, std::stop_token stop) = 0;
  // Decelerates and holds; the running move returns Cancelled.
  virtual DeviceResult stop() = 0;
  // Scales the speed of all motion like the teach pendant's slider: fraction in (0, 1]
  // (InvalidCommand otherwise); takes effect at once, also on a running move.
  virtual DeviceResult setSpeedFraction(double fraction) = 0;
  // After the operator acknowledged a fault: unlocks a protective stop, reconnects. Fails with
  // the fault's status while its cause remains (an emergency stop still pressed).
  virtual DeviceResult resetFault() = 0;
};

// What the fingers are doing, as the 2F-85 reports it (gOBJ).
enum class GripperObjectStatus {
  Moving,          // towards the requested position, nothing met
  StoppedOpening,  // stopped on an object while opening
  StoppedClosing,  // stopped on an object while closing: something is held
  AtPosition,      // reached the requested position: nothing met
};
std::string_view toString(GripperObjectStatus status);

struct GripperState {
  double width = 0.0;  // opening between the fingers, m
  GripperObjectStatus object = GripperObjectStatus::AtPosition;
  bool active = false;
  DeviceStatus status = DeviceStatus::NotConnected;  // Ok when it takes commands
  std::string fault;  // the gripper's own fault, when status is Fault
  DeviceClock::time_point stamp{};
  bool holding() const { return object == GripperObjectStatus::StoppedClosing; }
};

// Whether moveTo waits for the fingers to stop or returns once they are moving (the fingers
// then move while the arm does).
enum class FingerWait { UntilStopped, Return };

class Gripper {
 public:
  Gripper() = default;
  Gripper(const Gripper&) = delete;
  Gripper& operator=(const Gripper&) = delete;
  Gripper(Gripper&&) = delete;
  Gripper& operator=(Gripper&&) = delete;
  virtual ~Gripper() = default;

  virtual DeviceResult activate() = 0;
  // Opening between the fingers, m; speed m/s; force N.
  virtual DeviceResult moveTo(double width, double speed, double force, FingerWait wait,
                              std::stop_token stop) = 0;
  virtual GripperState state() const = 0;
  // Holds the fingers where they are (and whatever they hold).
  virtual DeviceResult stop() = 0;
  virtual DeviceResult resetFault() = 0;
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
  // The next frame, stamped with its capture time; Timeout when none comes within `timeout`.
  virtual DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) = 0;
  virtual DeviceStatus status() const = 0;
  virtual DeviceResult resetFault() = 0;
};

}  // namespace busboy
