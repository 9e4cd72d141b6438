// --cell FILE, shared by the tools: the cell file (model/cell_file.h, docs/cell-file.md) read at
// start-up, or the design's cell when there is none. A tool binds --cell to a path with
// CommandLine::option, refuses --arm beside it (the file names the arm), reads the cell with
// loadToolCell before it does anything else and uses the ToolCell's values where it would use
// defaultCell(), overheadCameraPose(), CameraIntrinsics{} and the URDF's base.
#pragma once

#include <optional>
#include <string>

#include "kinematics/urdf_robot.h"
#include "model/cell_file.h"

namespace busboy::cli {

// The help lines every tool prints for --cell, in the column of the tools' other options.
std::string cellHelp();

// The cell a tool runs in.
struct ToolCell {
  CellFile file = defaultCellFile();  // with --cell, the file's; else the design's cell with --arm
  std::optional<std::string> path;    // the file it came from; nullopt: the design's cell
};

// Reads the file at `path`; without one, the design's cell with `arm` (the tool's --arm). Throws
// CellFileError naming the file, the field and the value.
ToolCell loadToolCell(const std::optional<std::string>& path, const std::string& arm = "ur5");

// The message refusing --arm beside --cell, "" when they are not both given.
std::string armBesideCell(bool arm_given, bool cell_given);

// With a cell file, puts `robot` where the file says its base stands (table frame) with the
// file's tool offset: the kinematic model and the URDF's fixed joint above base_link, so that
// the twin draws the arm where the planner thinks it is. Without a file `robot` is unchanged:
// the URDF of each arm places its base itself (the UR5e's 2 cm further back).
void placeRobot(UrdfRobot& robot, const ToolCell& cell);

}  // namespace busboy::cli
