#include "kinematics/robot_model.h"

#include <cmath>

#include "common/format.h"
#include "model/cell_parameters.h"

namespace busboy {

RobotModel::RobotModel(UrParameters parameters, const Eigen::Isometry3d& base_in_table,
                       double tool_offset)
    : parameters_(std::move(parameters)),
      base_in_table_(base_in_table),
      flange_to_tool_(Eigen::Translation3d(0.0, 0.0, tool_offset)),
      table_in_base_(base_in_table.inverse(Eigen::Isometry)),
      tool_to_flange_(flange_to_tool_.inverse(Eigen::Isometry)) {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    cos_alpha_[i] = std::cos(parameters_.alpha[i]);
    sin_alpha_[i] = std::sin(parameters_.alpha[i]);
  }
}

bool RobotModel::withinLimits(const JointVector& q) const {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    if (!(q[i] >= parameters_.lower[i] && q[i] <= parameters_.upper[i])) return false;
  }
  return true;
}

std::optional<std::string> RobotModel::limitViolation(const JointVector& q) const {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    if (q[i] >= parameters_.lower[i] && q[i] <= parameters_.upper[i]) continue;
    return "joint " + std::to_string(i + 1) + " at " + formatFixed(q[i], 3) + " rad is outside [" +
           formatFixed(parameters_.lower[i], 3) + ", " + formatFixed(parameters_.upper[i], 3) + "]";
  }
  return std::nullopt;
}

Eigen::Isometry3d RobotModel::jointTransform(std::size_t i, double theta) const {
  return dhTransform(theta, parameters_.d[i], parameters_.a[i], cos_alpha_[i], sin_alpha_[i]);
}

RobotModel defaultCellRobot() {
  const CellParameters& cell = defaultCell();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(cell.robot_base.x, cell.robot_base.y, 0.0);
  return RobotModel(ur5Parameters(), base, cell.tcp_offset);
}

Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha) {
  return dhTransform(theta, d, a, std::cos(alpha), std::sin(alpha));
}

Eigen::Isometry3d dhTransform(double theta, double d, double a, double ca, double sa) {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  Eigen::Isometry3d t;
  t.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  t.translation() << a * ct, a * st, d;
  t.makeAffine();
  return t;
}

void forwardKinematics(const RobotModel& model, KinematicsData& data, const JointVector& q) {
  data.frames[0] = model.baseInTable();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    data.frames[i + 1] = data.frames[i] * model.jointTransform(i, q[i]);
  }
  data.tool = data.frames[kArmJoints] * model.flangeToTool();
}

Eigen::Isometry3d flangePose(const RobotModel& model, const JointVector& q) {
  KinematicsData data;
  forwardKinematics(model, data, q);
  return data.frames[kArmJoints];
}

Eigen::Isometry3d toolPose(const RobotModel& model, const JointVector& q) {
  KinematicsData data;
  forwardKinematics(model, data, q);
  return data.tool;
}

Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& point, double theta) {
  Eigen::Matrix3d r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  r.col(0) = Eigen::Vector3d(c, s, 0.0);
  r.col(1) = Eigen::Vector3d(s, -c, 0.0);
  r.col(2) = Eigen::Vector3d(0.0, 0.0, -1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = point;
  return pose;
}

}  // namespace busboy
