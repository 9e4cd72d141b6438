// Shared by the execution tests: the design's cell in motion (its UR5, limits and workspace),
// made once per test program.
#pragma once

#include "execution/cell_motion.h"
#include "kinematics/robot_model.h"
#include "model/cell_parameters.h"

namespace busboy::test {

inline const CellMotion& designMotion() {
  static const CellMotion motion(defaultCellRobot(), defaultCell());
  return motion;
}

}  // namespace busboy::test
