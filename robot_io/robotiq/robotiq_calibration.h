// The 2F-85's position counts (0 open .. 255 closed) as the opening between the fingers in
// metres. The count range the fingers really travel differs from gripper to gripper (the manual's
// full-open request reports a few counts above 0; a close on nothing stops near 227-230), so
// the map is linear between two measured ends: the count fully open (the stroke, 0.085 m) and
// the count closed on nothing (0 m). The constructor refuses ends that cannot be a clean
// measurement. Digest 6.3; the S85 driver's nominal ends are 3 and 230. Also the speed (m/s)
// and force (N) of a move as the counts rSP and rFR.
#pragma once

#include <cstdint>

#include "robotiq/robotiq_status.h"

namespace busboy {

inline constexpr double kRobotiq2F85Stroke = 0.085;  // m, the design's maximum opening
// The design's speed and force ranges of the 2F-85 (design section 3; the manual's figures are
// unverified in the digest), mapped linearly onto the counts 0..255.
inline constexpr double kRobotiq2F85MinSpeed = 0.02;   // m/s at count 0
inline constexpr double kRobotiq2F85MaxSpeed = 0.15;   // m/s at count 255
inline constexpr double kRobotiq2F85MinForce = 20.0;   // N at count 0
inline constexpr double kRobotiq2F85MaxForce = 235.0;  // N at count 255

// The rSP / rFR count for a finger speed in m/s / a grip force in N, rounded. Throws
// std::invalid_argument naming the value outside the range (or not a number).
std::uint8_t robotiqSpeedCount(double speed);
std::uint8_t robotiqForceCount(double force);

class RobotiqCalibration {
 public:
  // Measured counts, 0..255; stroke in m, (0, 0.15]. Throws std::invalid_argument naming the
  // value when a count is out of 0..255, the open end is above 50 (the fingers did not open),
  // the ends are less than 150 counts apart (they met something, or did not close), or the
  // stroke is not a length a Robotiq 2F gripper has.
  RobotiqCalibration(int open_count, int closed_count, double stroke = kRobotiq2F85Stroke);
  RobotiqCalibration(const RobotiqCalibration&) = default;
  RobotiqCalibration& operator=(const RobotiqCalibration&) = default;
  RobotiqCalibration(RobotiqCalibration&&) = default;
  RobotiqCalibration& operator=(RobotiqCalibration&&) = default;
  ~RobotiqCalibration() = default;

  // From the status read after a full open and after a full close on nothing. Also refuses a
  // gripper not active or in fault, and an end where the fingers met an object.
  static RobotiqCalibration fromStatus(const RobotiqStatus& open, const RobotiqStatus& closed,
                                       double stroke = kRobotiq2F85Stroke);
  // The S85 driver's ends (3 and 230), until the user calibrates.
  static RobotiqCalibration nominal() { return RobotiqCalibration(3, 230); }

  // Opening at a count, m, clipped to [0, stroke] (counts beyond the ends read as the end).
  // Throws std::invalid_argument for a count outside 0..255.
  double widthAt(int count) const;
  // The count to request for an opening in m, rounded, within [open, closed]. Throws
  // std::invalid_argument for a width outside [0, stroke] or not a number.
  std::uint8_t countFor(double width) const;

  int openCount() const { return open_; }
  int closedCount() const { return closed_; }
  double stroke() const { return stroke_; }  // m
  double metresPerCount() const { return stroke_ / (closed_ - open_); }

 private:
  int open_;
  int closed_;
  double stroke_;
};

}  // namespace busboy
