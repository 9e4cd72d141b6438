#include "ur/ur_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/format.h"

namespace busboy {
namespace {

constexpr double kTwistTolerance = 1e-3;    // rad
constexpr double kLengthPlausible = 0.005;  // m

void checkLength(const std::string& model, const char* name, std::size_t joint, double value,
                 double nominal) {
  if (!std::isfinite(value) || std::abs(value - nominal) > kLengthPlausible) {
    throw std::invalid_argument(
        "the robot's calibration has " + std::string(name) + std::to_string(joint + 1) + " = " +
        std::to_string(value) + " m, more than 5 mm from the " + model + "'s nominal " +
        std::to_string(nominal) + " m: is the controller's arm a " + model + "?");
  }
}

bool twistsUsable(const UrParameters& p, const KinematicsInfo& k) {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    if (!std::isfinite(k.dh_alpha[i]) || std::abs(k.dh_alpha[i] - p.alpha[i]) > kTwistTolerance)
      return false;
    if (!std::isfinite(k.dh_theta[i]) || std::abs(k.dh_theta[i]) > kTwistTolerance) return false;
  }
  return true;
}

}  // namespace

RobotModel calibratedModel(const RobotModel& nominal, const KinematicsInfo& calibration) {
  UrParameters p = nominal.parameters();
  const bool twists = twistsUsable(p, calibration);
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    checkLength(p.name, "d", i, calibration.dh_d[i], p.d[i]);
    checkLength(p.name, "a", i, calibration.dh_a[i], p.a[i]);
    p.d[i] = calibration.dh_d[i];
    p.a[i] = calibration.dh_a[i];
    if (twists) p.alpha[i] = calibration.dh_alpha[i];
  }
  p.name += " (calibrated)";
  return RobotModel(p, nominal.baseInTable(), nominal.toolOffset());
}

CalibrationReport compareCalibration(const RobotModel& nominal, const RobotModel& calibrated,
                                     const KinematicsInfo& calibration) {
  CalibrationReport r;
  const UrParameters& n = nominal.parameters();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    r.largest_d_offset = std::max(r.largest_d_offset, std::abs(calibration.dh_d[i] - n.d[i]));
    r.largest_a_offset = std::max(r.largest_a_offset, std::abs(calibration.dh_a[i] - n.a[i]));
    r.largest_alpha_offset =
        std::max(r.largest_alpha_offset, std::abs(calibration.dh_alpha[i] - n.alpha[i]));
    r.largest_theta_offset = std::max(r.largest_theta_offset, std::abs(calibration.dh_theta[i]));
  }
  r.twists_kept_nominal = !twistsUsable(n, calibration);
  // Joint configurations of a top-down tool over the table, elbow up, as the cell's grasps have.
  int count = 0;
  for (double j1 = -0.9; j1 <= 0.9 + 1e-9; j1 += 0.3) {
    for (double j2 = -1.9; j2 <= -1.1 + 1e-9; j2 += 0.2) {
      for (double j3 = 1.0; j3 <= 2.2 + 1e-9; j3 += 0.3) {
        const JointVector q{j1, j2, j3, -M_PI / 2 - j2 - j3, -M_PI / 2, 0.0};
        const double e =
            (toolPose(nominal, q).translation() - toolPose(calibrated, q).translation()).norm();
        r.tool_error_mean += e;
        r.tool_error_max = std::max(r.tool_error_max, e);
        ++count;
      }
    }
  }
  r.tool_error_mean /= count;
  r.summary = "the robot's calibration: d up to " + formatFixed(r.largest_d_offset * 1000, 2) +
              " mm and a up to " + formatFixed(r.largest_a_offset * 1000, 2) +
              " mm from the nominal " + n.name + "; the nominal model would put the tool " +
              formatFixed(r.tool_error_mean * 1000, 2) + " mm (mean), " +
              formatFixed(r.tool_error_max * 1000, 2) + " mm (worst) from where this robot has it" +
              (r.twists_kept_nominal
                   ? "; its twist and angle offsets are beyond what busboy's IK takes, kept nominal"
                   : "");
  return r;
}

}  // namespace busboy
