#include "emulator/emulated_gripper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robotiq/robotiq_calibration.h"

namespace busboy {
namespace {

constexpr std::uint8_t kMovingCurrent = 16;  // counts (160 mA, the manual's example of a move)

// Counts per simulated second at an rSP count: the speed range mapped over the nominal stroke.
double rateFor(std::uint8_t speed) {
  const double m_per_s =
      kRobotiq2F85MinSpeed + (kRobotiq2F85MaxSpeed - kRobotiq2F85MinSpeed) * speed / 255.0;
  return m_per_s / RobotiqCalibration::nominal().metresPerCount();
}

}  // namespace

EmulatedGripper::EmulatedGripper(Options options)
    : options_(options), epoch_(std::chrono::steady_clock::now()) {
  if (!(options.time_scale > 0.0 && std::isfinite(options.time_scale))) {
    throw std::invalid_argument("EmulatedGripper: time_scale " +
                                std::to_string(options.time_scale) + " is not > 0");
  }
}

double EmulatedGripper::now() const {
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - epoch_;
  return wall.count() * options_.time_scale;
}

double EmulatedGripper::positionAt(double t) const {
  if (!motion_) return position_;
  const Motion& m = *motion_;
  const double travelled = std::max(0.0, t - m.start) * m.rate;
  const double distance = std::abs(m.to - m.from);
  if (travelled >= distance) return m.to;
  return m.from + (m.to > m.from ? travelled : -travelled);
}

GripperObjectStatus EmulatedGripper::objectAt(double t) const {
  if (!motion_) return object_;
  return positionAt(t) == motion_->to ? motion_->outcome : GripperObjectStatus::Moving;
}

RobotiqActivation EmulatedGripper::activationAt(double t) const {
  if (!request_.activate || !activation_start_) return RobotiqActivation::Reset;
  return t - *activation_start_ >= kActivationTime ? RobotiqActivation::Active
                                                   : RobotiqActivation::Activating;
}

void EmulatedGripper::holdAt(double t) {
  if (!motion_) return;
  position_ = positionAt(t);
  object_ = objectAt(t);
  motion_.reset();
}

void EmulatedGripper::startMotion(double t) {
  holdAt(t);
  const double from = position_;
  const int target = request_.position;
  Motion m;
  m.from = from;
  m.start = t;
  m.rate = rateFor(request_.speed);
  if (target > from) {  // closing: counts grow towards closed
    const bool item = target < kItemLimitCount;
    const bool empty = empty_grasps_ > 0;
    if (empty) --empty_grasps_;
    m.to = std::min<double>(target, kClosedCount);
    m.outcome =
        item && !empty ? GripperObjectStatus::StoppedClosing : GripperObjectStatus::AtPosition;
  } else {
    m.to = std::max<double>(target, kOpenCount);
    m.outcome = GripperObjectStatus::AtPosition;
  }
  if (m.to == from) {  // already there (or at the end it asked beyond): no travel
    object_ = m.outcome;
    return;
  }
  motion_ = m;
}

void EmulatedGripper::request(const RobotiqActionRequest& r) {
  ++requests_;
  std::lock_guard lock(mutex_);
  const double t = now();
  const RobotiqActionRequest previous = request_;
  const RobotiqActivation was = activationAt(t);
  request_ = r;
  if (!r.activate) {
    // A reset: the fingers stop, activation and any fault clear; a motion asked for with it is
    // refused (0x07).
    holdAt(t);
    activation_start_.reset();
    motion_accepted_ = false;
    fault_ = r.go_to ? static_cast<std::uint8_t>(RobotiqFault::ActivationBitNotSet) : 0;
    return;
  }
  if (!previous.activate) activation_start_ = t;  // rACT 0 -> 1
  if (!r.go_to) {
    holdAt(t);  // rGTO 0 holds the fingers (and what they hold)
    motion_accepted_ = false;
    return;
  }
  if (robotiqFaultBlocksMotion(fault_)) return;  // stopped until a reset
  if (was != RobotiqActivation::Active) {
    fault_ = static_cast<std::uint8_t>(RobotiqFault::ActionDelayed);
    motion_accepted_ = false;
    return;
  }
  const bool changed =
      previous.position != r.position || previous.speed != r.speed || previous.force != r.force;
  if (motion_accepted_ && !changed) return;  // the same request again: nothing new to do
  fault_ = 0;
  motion_accepted_ = true;
  startMotion(t);
}

RobotiqActionRequest EmulatedGripper::lastRequest() const {
  std::lock_guard lock(mutex_);
  return request_;
}

RobotiqStatus EmulatedGripper::status() const {
  ++reads_;
  std::lock_guard lock(mutex_);
  const double t = now();
  RobotiqStatus s;
  s.activated = request_.activate;
  s.go_to = request_.go_to;
  s.activation = activationAt(t);
  // Until activated the manual's status reads gOBJ 0 (its examples: 0x00, 0x11 activating).
  s.object = s.activation == RobotiqActivation::Active ? objectAt(t) : GripperObjectStatus::Moving;
  s.fault = fault_;
  s.requested_position = request_.position;
  s.position = static_cast<std::uint8_t>(std::lround(positionAt(t)));
  s.current = s.object == GripperObjectStatus::Moving && motion_ ? kMovingCurrent : 0;
  return s;
}

void EmulatedGripper::injectFault(std::uint8_t code) {
  if (code == 0 || code > 0x0F) {
    throw std::invalid_argument("EmulatedGripper::injectFault: code " + std::to_string(code) +
                                " is not a fault 0x01..0x0F");
  }
  std::lock_guard lock(mutex_);
  holdAt(now());
  fault_ = code;
  motion_accepted_ = false;
}

void EmulatedGripper::emptyNextGrasps(int n) {
  if (n < 0) {
    throw std::invalid_argument("EmulatedGripper::emptyNextGrasps: " + std::to_string(n) +
                                " is negative");
  }
  std::lock_guard lock(mutex_);
  empty_grasps_ = n;
}

}  // namespace busboy
