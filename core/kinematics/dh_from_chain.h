// Standard Denavit-Hartenberg parameters derived from a serial chain's geometry at its zero pose,
// whatever frames its description uses (URDF joint origins in any convention).
//
// A chain of revolute joints is fixed by the lines of its joint axes at zero and the pose of its
// end frame at zero (the product of exponentials); the DH frames are built from those lines:
// z_k along the axis of joint k+1 (its positive sense), x_k along the common normal of axes k and
// k+1, pointing so that joint k's zero offset theta_k is as small as possible (for parallel axes
// the normal through o_{k-1}, so d_k = 0; for intersecting axes the one at the intersection).
// Frame 0 stands on axis 1 where `base_point` projects onto it, its x axis that of frame 1
// (theta_1 = 0); frame 6 is the given end frame, which must be reachable from frame 5 by
// Rz(theta_6) Tz(d_6) Tx(a_6) Rx(alpha_6) (flange_misfit says how far it is from that).
// Then, for every q, base * prod_k Rz(q_k + theta_k) Tz(d_k) Tx(a_k) Rx(alpha_k) is the chain's
// end frame.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "model/joints.h"

namespace busboy {

struct AxisLine {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit, the joint's positive sense
};

struct DhChain {
  JointVector d{};
  JointVector a{};
  JointVector alpha{};
  JointVector theta{};  // each joint's zero offset: the DH angle at the chain's zero pose
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // DH frame 0 in the chain's frame
  // The end frame against frame 5: the angle of its z axis to axis 6 (rad), the distance of its
  // origin from axis 6 (m), and how far it is from any DH transform (m or rad, the larger).
  double flange_tilt = 0.0;
  double flange_off_axis = 0.0;
  double flange_misfit = 0.0;
};

// axes[k]: joint k+1's axis at zero; base_point: the point frame 0 stands at (projected onto axis
// 1); flange: the end frame at zero. All in one frame (the chain's root).
DhChain dhFromAxes(const std::array<AxisLine, kArmJoints>& axes, const Eigen::Vector3d& base_point,
                   const Eigen::Isometry3d& flange);

// How `chain` differs from a Universal Robots arm (alpha = pi/2, 0, 0, pi/2, -pi/2, 0; a1 = a4 =
// a5 = a6 = 0; d2 = d3 = 0; no zero offsets; end frame on axis 6 with its z along it), each item
// naming the joints (joints[k] is joint k+1's name) or the end frame; empty for a UR. Lengths and
// angles within `tolerance` (m, rad) count as equal.
std::vector<std::string> urFormDeviations(const DhChain& chain,
                                          const std::array<std::string, kArmJoints>& joints,
                                          const std::string& flange_link, double tolerance);

}  // namespace busboy
