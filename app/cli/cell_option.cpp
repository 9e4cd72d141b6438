#include "cli/cell_option.h"

#include <map>

namespace busboy::cli {

std::string cellHelp() {
  return "  --cell FILE        the cell file (docs/cell-file.md): camera intrinsics and pose, robot\n"
         "                     base and arm, table, bin, gripper and tableware sizes (default: the\n"
         "                     design's cell); a bad file is refused with its field and value\n";
}

ToolCell loadToolCell(const std::optional<std::string>& path, const std::string& arm) {
  ToolCell cell;
  if (path) {
    cell.file = readCellFile(*path);
    cell.path = path;
  } else {
    cell.file.arm = arm;
  }
  return cell;
}

std::string armBesideCell(bool arm_given, bool cell_given) {
  if (!arm_given || !cell_given) return "";
  return "--arm and --cell: the cell file names the arm (robot.arm); give one of them";
}

void placeRobot(UrdfRobot& robot, const ToolCell& cell) {
  if (!cell.path) return;
  const CellFile& f = cell.file;
  // The link the arm's first joint turns on, and where it sits on the model's base frame (they
  // differ in some descriptions' conventions); it moves with the base.
  const std::map<std::string, Eigen::Isometry3d> poses = linkPoses(robot, {});
  std::string base_link;
  for (const UrdfJoint& joint : robot.joints) {
    if (joint.name == "shoulder_pan_joint") base_link = joint.parent;
  }
  const auto link_pose = poses.find(base_link);
  const Eigen::Isometry3d link_on_base =
      link_pose == poses.end() ? Eigen::Isometry3d::Identity()
                               : robot.model.baseInTable().inverse() * link_pose->second;
  robot.model = RobotModel(robot.model.parameters(), f.base_in_table, f.cell.tcp_offset);
  for (UrdfJoint& joint : robot.joints) {
    if (joint.child != base_link || joint.type != UrdfJoint::Type::Fixed) continue;
    const auto parent = poses.find(joint.parent);
    const Eigen::Isometry3d parent_pose =
        parent == poses.end() ? Eigen::Isometry3d::Identity() : parent->second;
    joint.origin = parent_pose.inverse() * f.base_in_table * link_on_base;
  }
}

}  // namespace busboy::cli
