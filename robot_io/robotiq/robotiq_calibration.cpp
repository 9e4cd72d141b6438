#include "robotiq/robotiq_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace busboy {
namespace {

// A clean measurement of a 2F-85 leaves the open end near 0 and spans about 227 counts; these
// bounds refuse a failed measurement while leaving room for grippers that differ.
constexpr int kMaxOpenCount = 50;
constexpr int kMinSpan = 150;
constexpr double kMaxStroke = 0.15;  // m; the 2F-140's 0.140 fits, nothing Robotiq makes is larger
constexpr double kWidthTolerance = 1e-9;  // m; rounding in the caller's arithmetic

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void checkCount(const char* which, int count) {
  if (count < 0 || count > 255) {
    throw std::invalid_argument(std::string("Robotiq calibration: ") + which + " count " +
                                std::to_string(count) + " is not 0..255");
  }
}

void checkEnd(const char* which, const RobotiqStatus& s) {
  const std::string head = std::string("Robotiq calibration: ") + which + " end (count " +
                           std::to_string(s.position) + "): ";
  if (s.activation != RobotiqActivation::Active) {
    throw std::invalid_argument(head + "gripper " + std::string(toString(s.activation)) +
                                ", not active");
  }
  if (s.fault != 0) throw std::invalid_argument(head + "fault " + describeRobotiqFault(s.fault));
  if (s.object != GripperObjectStatus::AtPosition) {
    throw std::invalid_argument(head + "fingers " + std::string(toString(s.object)) +
                                ", not at the requested position with nothing met");
  }
}

std::uint8_t linearCount(const char* what, const char* unit, double value, double lo, double hi) {
  constexpr double kTolerance = 1e-9;  // relative: rounding in the caller's arithmetic
  if (!(value >= lo * (1 - kTolerance) && value <= hi * (1 + kTolerance))) {
    throw std::invalid_argument(std::string("Robotiq ") + what + " " + num(value) + " " + unit +
                                " is not in [" + num(lo) + ", " + num(hi) + "] " + unit);
  }
  const double count = std::clamp((value - lo) / (hi - lo) * 255.0, 0.0, 255.0);
  return static_cast<std::uint8_t>(std::lround(count));
}

}  // namespace

std::uint8_t robotiqSpeedCount(double speed) {
  return linearCount("speed", "m/s", speed, kRobotiq2F85MinSpeed, kRobotiq2F85MaxSpeed);
}

std::uint8_t robotiqForceCount(double force) {
  return linearCount("force", "N", force, kRobotiq2F85MinForce, kRobotiq2F85MaxForce);
}

RobotiqCalibration::RobotiqCalibration(int open_count, int closed_count, double stroke)
    : open_(open_count), closed_(closed_count), stroke_(stroke) {
  checkCount("open", open_count);
  checkCount("closed", closed_count);
  if (!(stroke > 0.0 && stroke <= kMaxStroke)) {
    throw std::invalid_argument("Robotiq calibration: stroke " + num(stroke) + " m is not in (0, " +
                                num(kMaxStroke) + "] m");
  }
  if (open_count > kMaxOpenCount) {
    throw std::invalid_argument("Robotiq calibration: open count " + std::to_string(open_count) +
                                " is above " + std::to_string(kMaxOpenCount) +
                                ": the fingers did not open fully");
  }
  if (closed_count - open_count < kMinSpan) {
    throw std::invalid_argument(
        "Robotiq calibration: closed count " + std::to_string(closed_count) + " is only " +
        std::to_string(closed_count - open_count) + " counts from the open count " +
        std::to_string(open_count) + " (at least " + std::to_string(kMinSpan) +
        "): the fingers met something or did not close");
  }
}

RobotiqCalibration RobotiqCalibration::fromStatus(const RobotiqStatus& open,
                                                  const RobotiqStatus& closed, double stroke) {
  checkEnd("open", open);
  checkEnd("closed", closed);
  return RobotiqCalibration(open.position, closed.position, stroke);
}

double RobotiqCalibration::widthAt(int count) const {
  if (count < 0 || count > 255) {
    throw std::invalid_argument("Robotiq position count " + std::to_string(count) +
                                " is not 0..255");
  }
  const double w = stroke_ * (closed_ - count) / (closed_ - open_);
  return std::clamp(w, 0.0, stroke_);
}

std::uint8_t RobotiqCalibration::countFor(double width) const {
  if (!(width >= -kWidthTolerance && width <= stroke_ + kWidthTolerance)) {
    throw std::invalid_argument("Robotiq opening " + num(width) + " m is not in [0, " +
                                num(stroke_) + "] m");
  }
  const double count = closed_ - width / stroke_ * (closed_ - open_);
  return static_cast<std::uint8_t>(
      std::clamp(static_cast<int>(std::lround(count)), open_, closed_));
}

}  // namespace busboy
