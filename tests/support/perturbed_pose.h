// A pose moved by `offset` (m, in the outer frame) and turned by `tilt_deg` (degrees about x, then
// y, then z of the outer frame): the calibration tests' cameras off their nominal pose.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

namespace busboy::test {

inline Eigen::Isometry3d perturbed(const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset,
                                   const Eigen::Vector3d& tilt_deg) {
  Eigen::Isometry3d out = pose;
  out.translation() += offset;
  const Eigen::Vector3d tilt = tilt_deg * M_PI / 180.0;
  out.linear() = (Eigen::AngleAxisd(tilt.x(), Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(tilt.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(tilt.z(), Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix() *
                 pose.linear();
  return out;
}

}  // namespace busboy::test
