// The URScript programs busboy sends to the controller (primary/secondary interface) for one
// move each, and how their end is known: every program writes its move id into an output integer
// register when it starts and into a second one when the motion has reached its target, and the
// RTDE client reads both back at the controller's rate. A move ends Ok only when the "reached"
// register carries its id; a protective or emergency stop, a program stopped from the pendant or
// a lost connection leave it unwritten, and the RTDE state says which.
//
// Registers 24..47 are the RTDE clients' range (ur-robotiq-protocols.md, section 5), so a
// fieldbus on 0..23 is never disturbed. Numbers are written in the shortest form that reads
// back to the same double, so the controller moves to exactly the planned target.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "model/joints.h"

namespace busboy {

inline constexpr int kMoveStartedRegister = 24;  // output_int_register_24: the move running
inline constexpr int kMoveReachedRegister = 25;  // output_int_register_25: the move at its target

// Accelerations and speeds as URScript takes them: movej in rad/s^2 and rad/s, movel in m/s^2
// and m/s; each must be finite and positive.
struct MoveProfile {
  double acceleration = 0.0;
  double speed = 0.0;
};

// "def busboy_move_<id>(): ... end\n" moving the joints to `q` (rad, base to wrist 3).
// Throws std::invalid_argument naming the value for a non-finite joint, a profile that is not
// positive, or an id below 1 (0 is the registers' value before any move).
std::string movejProgram(std::int32_t id, const JointVector& q, const MoveProfile& profile);
// Linear in tool space to `tool_pose` (the tool centre point in the robot's base frame, m; the
// rotation sent as an axis-angle vector, rad).
std::string movelProgram(std::int32_t id, const Eigen::Isometry3d& tool_pose,
                         const MoveProfile& profile);
// The same with the TCP set first (`flange_to_tcp`, the tool centre point in the flange frame),
// so the move does not depend on the TCP of the robot's installation.
std::string movelProgram(std::int32_t id, const Eigen::Isometry3d& tool_pose,
                         const MoveProfile& profile, const Eigen::Isometry3d& flange_to_tcp);
// Decelerates the joints at `deceleration` rad/s^2 (the planned one), ending whatever runs.
std::string stopProgram(double deceleration);

// The shortest decimal text that reads back to `value` ("1.4", "-0.0001", "3.141592653589793").
std::string scriptNumber(double value);

}  // namespace busboy
