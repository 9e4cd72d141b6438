// The kinematic description of a Universal Robots arm: standard Denavit-Hartenberg parameters
// (T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)), joint limits and speed limits. Metres, radians.
#pragma once

#include <string>

#include "model/joints.h"

namespace busboy {

struct UrParameters {
  std::string name;     // "ur5", "ur5e"
  JointVector d{};      // offsets along z_{i-1}, m
  JointVector a{};      // lengths along x_i, m
  JointVector alpha{};  // twists about x_i, rad
  JointVector lower{};  // joint limits, rad
  JointVector upper{};
  JointVector max_speed{};  // rad/s
};

// UR5 (CB3): d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823; limits +-2 pi,
// pi rad/s per joint.
UrParameters ur5Parameters();
// UR5e: d1 0.1625, a2 -0.425, a3 -0.3922, d4 0.1333, d5 0.0997, d6 0.0996.
UrParameters ur5eParameters();

}  // namespace busboy
