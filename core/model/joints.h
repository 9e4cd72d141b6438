// The arm's joint vector, shared by the kinematics, the devices and everything between: six
// angles in radians, base to wrist 3.
#pragma once

#include <array>
#include <cstddef>

namespace busboy {

inline constexpr std::size_t kArmJoints = 6;
using JointVector = std::array<double, kArmJoints>;

}  // namespace busboy
