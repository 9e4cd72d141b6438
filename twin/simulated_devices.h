// The twin's arm and gripper: they execute commands kinematically (the arm follows movej and
// movel exactly as planned, the fingers reach the commanded opening) in simulated time, read off
// a shared clock, or paced to real time for the console. No OpenGL here: a batch evaluation runs
// them without a context.
#pragma once

#include <memory>

#include "devices/devices.h"
#include "kinematics/moves.h"
#include "kinematics/robot_model.h"

namespace busboy {

class SimulatedClock {
 public:
  // real_time_factor 0 runs as fast as possible; 1 sleeps for every simulated second.
  explicit SimulatedClock(double real_time_factor = 0.0) : factor_(real_time_factor) {}
  void advance(double seconds);
  double now() const { return now_; }

 private:
  double factor_;
  double now_ = 0.0;
};

class SimulatedArm final : public Arm {
 public:
  // limits: the moves' defaults, each command's a and v replace those of its kind;
  // checkpoint_spacing: how densely movel checks the line (m), as the plan was checked.
  SimulatedArm(RobotModel model, const JointVector& start, std::shared_ptr<SimulatedClock> clock,
               MotionLimits limits = {}, double checkpoint_spacing = 0.005);

  JointVector joints() const override { return joints_; }
  Eigen::Isometry3d toolPose() const override;
  DeviceResult moveJoints(const JointVector& target, double acceleration, double speed) override;
  DeviceResult moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed) override;
  DeviceResult stop() override { return DeviceResult::ok(); }
  DeviceStatus status() const override { return status_; }

  // Puts the arm into a protective stop (for tests of fault handling); any move clears nothing.
  void injectFault(DeviceStatus status) { status_ = status; }

 private:
  RobotModel model_;
  JointVector joints_;
  std::shared_ptr<SimulatedClock> clock_;
  MotionLimits limits_;
  double spacing_;
  DeviceStatus status_ = DeviceStatus::Ok;
};

class SimulatedGripper final : public Gripper {
 public:
  SimulatedGripper(double stroke, double settle_s, std::shared_ptr<SimulatedClock> clock);

  DeviceResult activate() override;
  DeviceResult moveTo(double width, double speed, double force, bool wait = true) override;
  double width() const override { return width_; }
  bool objectDetected() const override { return detected_; }
  DeviceStatus status() const override { return active_ ? DeviceStatus::Ok : DeviceStatus::NotReady; }

 private:
  double stroke_;
  double settle_;
  std::shared_ptr<SimulatedClock> clock_;
  double width_;
  bool active_ = false;
  bool detected_ = false;
};

}  // namespace busboy
