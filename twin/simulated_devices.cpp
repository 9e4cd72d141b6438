#include "simulated_devices.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "common/format.h"

namespace busboy {

void SimulatedClock::advance(double seconds) {
  now_ += seconds;
  if (factor_ > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds * factor_));
}

SimulatedArm::SimulatedArm(RobotModel model, const JointVector& start, std::shared_ptr<SimulatedClock> clock,
                           MotionLimits limits, double checkpoint_spacing)
    : model_(std::move(model)), joints_(start), clock_(std::move(clock)), limits_(limits), spacing_(checkpoint_spacing) {}

Eigen::Isometry3d SimulatedArm::toolPose() const { return busboy::toolPose(model_, joints_); }

DeviceResult SimulatedArm::moveJoints(const JointVector& target, double acceleration, double speed) {
  if (status_ != DeviceStatus::Ok) return DeviceResult::failed(status_, "the arm is in " + std::string(toString(status_)));
  if (const auto violation = model_.limitViolation(target)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "movej: target " + *violation);
  }
  if (!(acceleration > 0.0) || !(speed > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "movej needs a positive acceleration and speed");
  }
  MotionLimits limits = limits_;
  limits.joint_acceleration = acceleration;
  limits.joint_speed = speed;
  const JointMove move(model_, joints_, target, limits);
  clock_->advance(move.duration());
  joints_ = target;
  return DeviceResult::ok();
}

DeviceResult SimulatedArm::moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed) {
  if (status_ != DeviceStatus::Ok) return DeviceResult::failed(status_, "the arm is in " + std::string(toString(status_)));
  if (!(acceleration > 0.0) || !(speed > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "movel needs a positive acceleration and speed");
  }
  std::string reason;
  MotionLimits limits = limits_;
  limits.linear_acceleration = acceleration;
  limits.linear_speed = speed;
  const auto move = LinearMove::plan(model_, joints_, target, limits, &reason, spacing_);
  if (!move) return DeviceResult::failed(DeviceStatus::InvalidCommand, "movel: " + reason);
  clock_->advance(move->duration());
  joints_ = move->to();
  return DeviceResult::ok();
}

SimulatedGripper::SimulatedGripper(double stroke, double settle_s, std::shared_ptr<SimulatedClock> clock)
    : stroke_(stroke), settle_(settle_s), clock_(std::move(clock)), width_(stroke) {}

DeviceResult SimulatedGripper::activate() {
  active_ = true;
  return DeviceResult::ok();
}

DeviceResult SimulatedGripper::moveTo(double width, double speed, double force, bool wait) {
  if (!active_) return DeviceResult::failed(DeviceStatus::NotReady, "the gripper is not activated");
  if (!(width >= 0.0 && width <= stroke_ + 1e-9)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "width " + formatMetres(width) + " outside 0 to " + formatMetres(stroke_));
  }
  if (!(speed > 0.0) || !(force > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "the gripper needs a positive speed and force");
  }
  if (wait) clock_->advance(std::abs(width - width_) / speed + settle_);
  // The plan closes onto the thickness of what it grasps: stopping short of shut means contact.
  // (A stroke made while the arm travels closes on nothing: only a waited-for close can detect.)
  detected_ = wait && width < width_ && width > 0.0005;
  width_ = width;
  return DeviceResult::ok();
}

}  // namespace busboy
