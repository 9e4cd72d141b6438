// The arm over a UR controller's real protocols: each move is a URScript program (movej or movel
// with the planned acceleration and speed) sent on the secondary interface, and its end is read
// back over RTDE at the controller's rate (urscript/move_script.h): Ok only when the program
// wrote the move's id into the "reached" register and the measured joints are at the target;
// a protective or emergency stop, a program stopped on the controller, a lost link or no start
// each end the move with their own status. stop() sends stopj with the planned deceleration and
// is safe from any thread. Nothing here unlocks a protective stop by itself: resetFault() does,
// and only the operator's Acknowledge calls it.
//
// Frames: the Arm interface's poses are the tool centre point in the table frame; the model
// (the robot's own calibration, ur_calibration.h, with the cell's base pose and tool offset)
// turns them into the base-frame poses URScript takes, and the measured joints into the pose
// state() reports.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>

#include "devices/devices.h"
#include "kinematics/moves.h"
#include "kinematics/robot_model.h"
#include "ur/ur_connection.h"

namespace busboy {

struct UrArmOptions {
  double stop_deceleration = 1.4;    // rad/s^2, stopj's (the planned movej acceleration)
  double joint_tolerance = 1e-3;     // rad: the arm is at a movej's target
  double position_tolerance = 1e-3;  // m: the tool is at a movel's target
  std::chrono::milliseconds start_timeout{1500};  // the program must start within this
  double speed_fraction =
      1.0;  // the slider to set at the start; the station lowers it on a real robot
};

class UrArm final : public Arm {
 public:
  // The connection and the model must outlive the arm.
  UrArm(UrConnection& connection, RobotModel model, UrArmOptions options = {});

  ArmState state() const override;
  DeviceResult moveJoints(const JointVector& target, double acceleration, double speed,
                          std::stop_token stop) override;
  DeviceResult moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed,
                          std::stop_token stop) override;
  DeviceResult stop() override;
  DeviceResult setSpeedFraction(double fraction) override;
  DeviceResult resetFault() override;

  const RobotModel& model() const { return model_; }
  // The moves sent and the time from sending a program to the first sample that moved, s (the
  // command-to-motion latency, for the benchmark).
  std::int32_t movesSent() const { return next_id_.load() - 1; }
  double lastStartLatency() const { return last_latency_.load(); }

 private:
  DeviceResult run(const std::string& program, std::int32_t id, const JointVector* joints,
                   const Eigen::Isometry3d* pose, double expected_s, std::stop_token stop);
  DeviceResult ready() const;
  DeviceResult halt(std::string why);

  UrConnection& connection_;
  RobotModel model_;
  UrArmOptions options_;
  std::atomic<std::int32_t> next_id_;
  std::atomic<unsigned> stops_{0};
  std::atomic<double> fraction_{1.0};
  std::atomic<double> last_latency_{0.0};
  std::atomic<bool> moving_{false};
};

}  // namespace busboy
