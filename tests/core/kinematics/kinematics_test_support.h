// Small helpers shared by the kinematics tests: pose distances, joint-vector comparisons and
// seeded random joint vectors.
#pragma once

#include <cmath>
#include <numbers>
#include <ostream>

#include <Eigen/Geometry>

#include "common/rng.h"
#include "kinematics/robot_model.h"
#include "model/vec.h"

namespace busboy::test {

inline constexpr double kPi = std::numbers::pi;

// The angle of R_a^T R_b, radians.
inline double rotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

inline double positionDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Largest absolute difference of two joint vectors, each joint compared modulo 2 pi.
inline double jointDistanceModTurn(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < kArmJoints; ++i)
    worst = std::max(worst, std::abs(wrapAngle(a[i] - b[i])));
  return worst;
}

// Largest absolute difference of two joint vectors, no wrapping.
inline double jointDistance(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < kArmJoints; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

inline JointVector randomJoints(Rng& rng, double lo, double hi) {
  JointVector q{};
  for (double& v : q) v = rng.uniform(lo, hi);
  return q;
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

inline Eigen::Matrix3d matrixFromColumns(const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                         const Eigen::Vector3d& z) {
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  return m;
}

// A UR5 standing at the origin of its own frame with the cell's tool.
inline RobotModel ur5AtOrigin(double tool_offset = 0.16) {
  return RobotModel(ur5Parameters(), Eigen::Isometry3d::Identity(), tool_offset);
}

inline std::ostream& printJoints(std::ostream& os, const JointVector& q) {
  os << "(";
  for (std::size_t i = 0; i < kArmJoints; ++i) os << (i ? ", " : "") << q[i];
  return os << ")";
}

}  // namespace busboy::test
