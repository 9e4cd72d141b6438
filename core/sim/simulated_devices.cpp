#include "sim/simulated_devices.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "common/format.h"

namespace busboy {
namespace {

bool stopped(const std::stop_token& token, const std::atomic<unsigned>& stops, unsigned at_start) {
  return token.stop_requested() || stops.load() != at_start;
}

DeviceResult cancelled(std::string_view what) {
  return DeviceResult::failed(DeviceStatus::Cancelled, std::string(what) + " stopped on request");
}

SafetyMode safetyModeOf(DeviceStatus fault) {
  switch (fault) {
    case DeviceStatus::ProtectiveStop: return SafetyMode::ProtectiveStop;
    case DeviceStatus::EmergencyStop: return SafetyMode::EmergencyStop;
    case DeviceStatus::Fault: return SafetyMode::Fault;
    default: return SafetyMode::Normal;
  }
}

}  // namespace

SimulatedClock::SimulatedClock(double real_time_factor) : factor_(real_time_factor) {
  BUSBOY_CHECK(real_time_factor >= 0.0,
               "the simulated clock's real-time factor must not be negative");
}

void SimulatedClock::advance(double seconds) {
  now_.store(now_.load() + seconds);
  if (factor_ > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds * factor_));
}

SimulatedArm::SimulatedArm(RobotModel model, const JointVector& start,
                           std::shared_ptr<SimulatedClock> clock, MotionLimits limits,
                           double checkpoint_spacing)
    : model_(std::move(model)),
      clock_(std::move(clock)),
      limits_(limits),
      spacing_(checkpoint_spacing),
      joints_(start) {
  BUSBOY_CHECK(clock_ != nullptr, "a simulated arm needs a clock");
}

ArmState SimulatedArm::state() const {
  const std::lock_guard lock(mutex_);
  ArmState s;
  s.joints = joints_;
  s.tool_pose = busboy::toolPose(model_, joints_);
  s.moving = moving_;
  s.speed_fraction = fraction_;
  const bool struck = fault_.status != DeviceStatus::Ok && !fault_.at;
  s.status = struck ? fault_.status : DeviceStatus::Ok;
  s.safety_mode = struck ? safetyModeOf(fault_.status) : SafetyMode::Normal;
  s.robot_mode = struck && fault_.status == DeviceStatus::ConnectionLost ? RobotMode::Disconnected
                 : moving_                                               ? RobotMode::Running
                                                                         : RobotMode::Idle;
  s.stamp = DeviceClock::now();
  return s;
}

JointVector SimulatedArm::currentJoints() const {
  const std::lock_guard lock(mutex_);
  return joints_;
}

DeviceResult SimulatedArm::refusal() const {
  return DeviceResult::failed(fault_.status,
                              "the arm is in " + std::string(toString(fault_.status)));
}

template <typename Move>
DeviceResult SimulatedArm::follow(const Move& move, std::stop_token stop) {
  const unsigned stops_at_start = stops_.load();
  const double duration = move.duration();
  double s = 0.0;  // time along the planned trajectory
  {
    const std::lock_guard lock(mutex_);
    moving_ = true;
  }
  const auto finish = [&](DeviceResult result) {
    const std::lock_guard lock(mutex_);
    moving_ = false;
    return result;
  };
  while (s < duration) {
    if (stopped(stop, stops_, stops_at_start)) return finish(cancelled("the move"));
    double fraction;
    std::optional<double> fault_in;  // simulated seconds until the injected fault strikes
    {
      const std::lock_guard lock(mutex_);
      fraction = fraction_;
      if (fault_.at) fault_in = std::max(0.0, *fault_.at - clock_->now());
    }
    // Unpaced, the rest of the move is one step; paced, one control period.
    const double rest = (duration - s) / fraction;
    double dt = clock_->paced() ? std::min(kSimulatedControlPeriod, rest) : rest;
    const bool strikes = fault_in && *fault_in <= dt;
    if (strikes) dt = *fault_in;
    clock_->advance(dt);
    s = std::min(duration, s + dt * fraction);
    const std::lock_guard lock(mutex_);
    joints_ = s >= duration ? move.to() : move.at(s);
    if (strikes) {
      fault_.at.reset();
      moving_ = false;
      return DeviceResult::failed(fault_.status, std::string(toString(fault_.status)) +
                                                     " during the move at " +
                                                     formatFixed(clock_->now(), 3) + " s");
    }
  }
  return finish(DeviceResult::ok());
}

DeviceResult SimulatedArm::moveJoints(const JointVector& target, double acceleration, double speed,
                                      std::stop_token stop) {
  {
    const std::lock_guard lock(mutex_);
    if (fault_.status != DeviceStatus::Ok && !fault_.at) return refusal();
  }
  if (const auto violation = model_.limitViolation(target)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, "movej: target " + *violation);
  }
  if (!(acceleration > 0.0) || !(speed > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                "movej needs a positive acceleration and speed");
  }
  MotionLimits limits = limits_;
  limits.joint_acceleration = acceleration;
  limits.joint_speed = speed;
  const JointMove move(model_, currentJoints(), target, limits);
  return follow(move, std::move(stop));
}

DeviceResult SimulatedArm::moveLinear(const Eigen::Isometry3d& target, double acceleration,
                                      double speed, std::stop_token stop) {
  {
    const std::lock_guard lock(mutex_);
    if (fault_.status != DeviceStatus::Ok && !fault_.at) return refusal();
  }
  if (!(acceleration > 0.0) || !(speed > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                "movel needs a positive acceleration and speed");
  }
  MotionLimits limits = limits_;
  limits.linear_acceleration = acceleration;
  limits.linear_speed = speed;
  const Result<LinearMove> move =
      LinearMove::plan(model_, currentJoints(), target, limits, spacing_);
  if (!move) return DeviceResult::failed(DeviceStatus::InvalidCommand, "movel: " + move.reason);
  return follow(*move, std::move(stop));
}

DeviceResult SimulatedArm::stop() {
  ++stops_;
  return DeviceResult::ok();
}

DeviceResult SimulatedArm::setSpeedFraction(double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                "speed fraction " + formatFixed(fraction, 3) + " outside (0, 1]");
  }
  const std::lock_guard lock(mutex_);
  fraction_ = fraction;
  return DeviceResult::ok();
}

DeviceResult SimulatedArm::resetFault() {
  const std::lock_guard lock(mutex_);
  if (fault_.status == DeviceStatus::EmergencyStop && estop_pressed_) {
    return DeviceResult::failed(DeviceStatus::EmergencyStop, "the emergency stop is still pressed");
  }
  fault_ = Fault{};
  return DeviceResult::ok();
}

void SimulatedArm::injectFault(DeviceStatus status, double after_s) {
  BUSBOY_CHECK(status != DeviceStatus::Ok && after_s >= 0.0,
               "inject a fault status, after a time >= 0");
  const std::lock_guard lock(mutex_);
  fault_.status = status;
  fault_.at = after_s > 0.0 ? std::optional<double>(clock_->now() + after_s) : std::nullopt;
  estop_pressed_ = status == DeviceStatus::EmergencyStop;
}

void SimulatedArm::releaseEmergencyStop() {
  const std::lock_guard lock(mutex_);
  estop_pressed_ = false;
}

SimulatedGripper::SimulatedGripper(double stroke, double settle_s,
                                   std::shared_ptr<SimulatedClock> clock)
    : stroke_(stroke), settle_(settle_s), clock_(std::move(clock)), width_(stroke) {
  BUSBOY_CHECK(clock_ != nullptr, "a simulated gripper needs a clock");
}

DeviceResult SimulatedGripper::activate() {
  const std::lock_guard lock(mutex_);
  if (!fault_.empty()) return DeviceResult::failed(DeviceStatus::Fault, fault_);
  active_ = true;
  return DeviceResult::ok();
}

DeviceResult SimulatedGripper::moveTo(double width, double speed, double force, FingerWait wait,
                                      std::stop_token stop) {
  const unsigned stops_at_start = stops_.load();
  double from;
  {
    const std::lock_guard lock(mutex_);
    if (!fault_.empty()) return DeviceResult::failed(DeviceStatus::Fault, fault_);
    if (!active_)
      return DeviceResult::failed(DeviceStatus::NotReady, "the gripper is not activated");
    from = width_;
  }
  if (!(width >= 0.0 && width <= stroke_ + 1e-9)) {
    return DeviceResult::failed(
        DeviceStatus::InvalidCommand,
        "width " + formatMetres(width) + " outside 0 to " + formatMetres(stroke_));
  }
  if (!(speed > 0.0) || !(force > 0.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                "the gripper needs a positive speed and force");
  }
  // Closing, or holding at the width already reached (a grasp as wide as the stroke).
  const bool closing = width <= from + 1e-9;
  if (wait == FingerWait::UntilStopped) {
    const double travel_s = std::abs(width - from) / speed;
    double t = 0.0;
    while (t < travel_s) {
      if (stopped(stop, stops_, stops_at_start)) return cancelled("the fingers");
      const double dt = clock_->paced() ? kSimulatedControlPeriod : travel_s - t;
      clock_->advance(std::min(dt, travel_s - t));
      t += dt;
      const std::lock_guard lock(mutex_);
      width_ = from + (width - from) * std::min(1.0, t / travel_s);
      object_ = GripperObjectStatus::Moving;
    }
    clock_->advance(settle_);
  }
  const std::lock_guard lock(mutex_);
  width_ = width;
  // The plan closes onto the thickness of what it grasps: meeting it there is contact. A stroke
  // made while the arm travels closes on nothing (it only presets the opening); nor does
  // shutting the fingers completely (an internal pull's closed jaws).
  object_ = wait == FingerWait::UntilStopped && closing && width > 0.0005 && something_to_grasp_
                ? GripperObjectStatus::StoppedClosing
                : GripperObjectStatus::AtPosition;
  return DeviceResult::ok();
}

GripperState SimulatedGripper::state() const {
  const std::lock_guard lock(mutex_);
  GripperState s;
  s.width = width_;
  s.object = object_;
  s.active = active_;
  s.status = !fault_.empty() ? DeviceStatus::Fault
             : active_       ? DeviceStatus::Ok
                             : DeviceStatus::NotReady;
  s.fault = fault_;
  s.stamp = DeviceClock::now();
  return s;
}

DeviceResult SimulatedGripper::stop() {
  ++stops_;
  return DeviceResult::ok();
}

DeviceResult SimulatedGripper::resetFault() {
  const std::lock_guard lock(mutex_);
  fault_.clear();
  return DeviceResult::ok();
}

void SimulatedGripper::setSomethingToGrasp(bool present) {
  const std::lock_guard lock(mutex_);
  something_to_grasp_ = present;
}

void SimulatedGripper::injectFault(std::string message) {
  BUSBOY_CHECK(!message.empty(), "an injected gripper fault needs a message");
  const std::lock_guard lock(mutex_);
  fault_ = std::move(message);
}

}  // namespace busboy
