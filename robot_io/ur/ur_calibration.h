// The robot's own kinematic calibration as the primary interface sends it (KinematicsInfo: the
// DH parameters each UR was measured with at the factory), turned into the model busboy's
// kinematics use, and how far it is from the nominal model.
//
// busboy's closed-form inverse kinematics assumes the nominal twists (alpha) and no joint-angle
// offsets (theta); a calibration whose twists differ from the nominal by more than 1 mrad or
// whose theta offsets exceed 1 mrad is kept for the d and a lengths only and the difference is
// named in the report. Moves in tool space (movel) are solved by the controller with its full
// calibration, so a grasp's descent lands where the calibrated robot puts it either way.
#pragma once

#include <string>

#include "kinematics/robot_model.h"
#include "primary/primary_packages.h"

namespace busboy {

struct CalibrationReport {
  double largest_d_offset = 0.0;      // m, |d - nominal d| over the joints
  double largest_a_offset = 0.0;      // m
  double largest_alpha_offset = 0.0;  // rad
  double largest_theta_offset = 0.0;  // rad
  // How far the nominal model puts the tool from where the calibrated robot has it, over a
  // spread of poses over the table (m): the error a plan made with the nominal model would have.
  double tool_error_mean = 0.0;
  double tool_error_max = 0.0;
  bool twists_kept_nominal = false;  // the calibration's alpha or theta could not be used
  std::string summary;               // one line for the log
};

// `nominal` with the calibration's d and a (and its alpha where within 1 mrad of the nominal).
// Throws std::invalid_argument naming the joint and value for a non-finite or implausible
// calibration (a length off by more than 5 mm: another robot model, not a calibration).
RobotModel calibratedModel(const RobotModel& nominal, const KinematicsInfo& calibration);
CalibrationReport compareCalibration(const RobotModel& nominal, const RobotModel& calibrated,
                                     const KinematicsInfo& calibration);

}  // namespace busboy
