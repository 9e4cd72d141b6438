// The two URScript moves the cell uses, with their durations and sampled trajectories.
//  - movej: joint space, every joint reaching its target together; the leading axis (the one
//    with the longest way) follows a trapezoid with acceleration a and speed v.
//  - movel: the tool centre point on a straight line in the table frame at tool acceleration a
//    and speed v, the orientation interpolated along; the joints follow by inverse kinematics.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/result.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/robot_model.h"
#include "kinematics/trapezoid.h"

namespace busboy {

struct MotionLimits {
  double joint_acceleration = 1.4;   // movej a, rad/s^2 (URScript default)
  double joint_speed = 1.05;         // movej v, rad/s
  double linear_acceleration = 1.2;  // movel a, m/s^2
  double linear_speed = 0.25;        // movel v, m/s
};

// The speed a movej's leading axis cruises at: v, or the slowest joint's limit if that is lower.
double jointMoveSpeed(const RobotModel& model, const MotionLimits& limits);

class JointMove {
 public:
  JointMove(const RobotModel& model, const JointVector& from, const JointVector& to,
            const MotionLimits& limits);

  double duration() const { return profile_.duration(); }
  const JointVector& from() const { return from_; }
  const JointVector& to() const { return to_; }
  // Joints after t seconds (clamped to the move).
  JointVector at(double t) const;

 private:
  JointVector from_;
  JointVector to_;
  Trapezoid profile_;  // of the leading axis
};

class LinearMove {
 public:
  // Plans the line from the tool pose at `from` to `to`; refused with the reason when some
  // point along it has no inverse kinematics solution near the previous one.
  // checkpoint_spacing (m) sets how densely the line is checked (at least both ends).
  static Result<LinearMove> plan(const RobotModel& model, const JointVector& from,
                                 const Eigen::Isometry3d& to, const MotionLimits& limits,
                                 double checkpoint_spacing = 0.005);
  // The same line for a caller that knows where it starts: `from` puts the tool at `from_pose`
  // (table frame) in configuration `branch`, as a sequence of moves in one configuration does.
  // It saves the forward kinematics and the branch search of the form above, which a planner
  // timing thousands of moves would otherwise repeat for every one.
  static Result<LinearMove> plan(const RobotModel& model, const JointVector& from,
                                 const Eigen::Isometry3d& from_pose, const IkBranch& branch,
                                 const Eigen::Isometry3d& to, const MotionLimits& limits,
                                 double checkpoint_spacing = 0.005);

  double duration() const { return duration_; }
  double length() const { return (end_.translation() - start_.translation()).norm(); }
  const JointVector& from() const { return samples_.front(); }
  const JointVector& to() const { return samples_.back(); }
  Eigen::Isometry3d poseAt(double t) const;
  // Joints after t seconds, interpolated between the IK checkpoints of the plan.
  JointVector at(double t) const;

 private:
  LinearMove(Eigen::Isometry3d start, Eigen::Isometry3d end, Trapezoid translation,
             double duration);
  double fractionAt(double t) const;
  // Both forms: `branch` is the start's configuration, none at a singular start.
  static Result<LinearMove> planFrom(const RobotModel& model, const JointVector& from,
                                     const Eigen::Isometry3d& start,
                                     const std::optional<IkBranch>& branch,
                                     const Eigen::Isometry3d& to, const MotionLimits& limits,
                                     double checkpoint_spacing);

  Eigen::Isometry3d start_;
  Eigen::Isometry3d end_;
  Trapezoid translation_;
  double duration_;
  std::vector<JointVector> samples_;  // joints at evenly spaced fractions of the path
};

}  // namespace busboy
