// The arm as the planner and the twin see it: an immutable model (DH parameters, limits, where
// the base stands in the table frame, where the tool centre point is on the flange) and a
// separate workspace of per-call state, after Pinocchio's Model/Data split:
// forwardKinematics(model, data, q) fills data.
//
// Frames: everything returned is in the table frame (origin at the table top's centre, z up),
// metres and radians. The tool frame's z axis points out of the flange, toward the fingertips;
// its x axis is the direction in which the jaws close.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kinematics/ur_parameters.h"

namespace busboy {

class RobotModel {
 public:
  // tool_offset: the tool centre point's distance from the flange along the flange's z axis.
  RobotModel(UrParameters parameters, const Eigen::Isometry3d& base_in_table, double tool_offset);
  RobotModel(const RobotModel&) = default;
  RobotModel& operator=(const RobotModel&) = default;
  RobotModel(RobotModel&&) = default;
  RobotModel& operator=(RobotModel&&) = default;
  ~RobotModel() = default;

  const UrParameters& parameters() const { return parameters_; }
  const Eigen::Isometry3d& baseInTable() const { return base_in_table_; }
  const Eigen::Isometry3d& flangeToTool() const { return flange_to_tool_; }
  // The inverses of the two, kept for the inverse kinematics' every call.
  const Eigen::Isometry3d& tableInBase() const { return table_in_base_; }
  const Eigen::Isometry3d& toolToFlange() const { return tool_to_flange_; }
  double toolOffset() const { return flange_to_tool_.translation().z(); }
  bool withinLimits(const JointVector& q) const;
  // Which joint breaks its limits and by what value, for messages; nullopt within the limits.
  std::optional<std::string> limitViolation(const JointVector& q) const;
  // Joint i's DH transform at angle theta.
  Eigen::Isometry3d jointTransform(std::size_t i, double theta) const;

 private:
  UrParameters parameters_;
  Eigen::Isometry3d base_in_table_;
  Eigen::Isometry3d flange_to_tool_;
  Eigen::Isometry3d table_in_base_;
  Eigen::Isometry3d tool_to_flange_;
  JointVector cos_alpha_{};
  JointVector sin_alpha_{};
};

// The default cell: a UR5 whose base stands at CellParameters::robot_base, tool centre point
// 0.16 below the flange.
RobotModel defaultCellRobot();

struct KinematicsData {
  // frames[0] is the base, frames[i] the frame after joint i (frames[6] the flange).
  std::array<Eigen::Isometry3d, kArmJoints + 1> frames;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
};

void forwardKinematics(const RobotModel& model, KinematicsData& data, const JointVector& q);
Eigen::Isometry3d flangePose(const RobotModel& model, const JointVector& q);
Eigen::Isometry3d toolPose(const RobotModel& model, const JointVector& q);

// One DH transform, T = Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha);
// The same with cos(alpha) and sin(alpha) given, for the hot loops of the kinematics.
Eigen::Isometry3d dhTransform(double theta, double d, double a, double cos_alpha, double sin_alpha);

// A tool pointing straight down at `point` (table frame), jaws closing along the table-plane
// direction theta.
Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& point, double theta);

}  // namespace busboy
