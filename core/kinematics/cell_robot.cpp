// loadCellRobot: the project's cell description, or a user's URDF; a robot-only description
// (the official ur_description's, say) is stood in the project's cell.
#include <algorithm>
#include <set>

#include "kinematics/urdf_robot.h"

namespace busboy {
namespace {

bool hasLink(const UrdfRobot& robot, const std::string& name) {
  return robot.root == name || std::any_of(robot.joints.begin(), robot.joints.end(),
                                           [&](const UrdfJoint& j) { return j.child == name; });
}

// `top` and every link below it.
std::set<std::string> subtree(const UrdfRobot& robot, const std::string& top) {
  std::set<std::string> links{top};
  for (const UrdfJoint& j : robot.joints) {  // parents come first
    if (links.count(j.parent)) links.insert(j.child);
  }
  return links;
}

// The link under the root whose subtree holds `link`.
std::string branchOf(const UrdfRobot& robot, std::string link) {
  for (bool moved = true; moved;) {
    moved = false;
    for (const UrdfJoint& j : robot.joints) {
      if (j.child != link || j.parent == robot.root) continue;
      link = j.parent;
      moved = true;
    }
  }
  return link;
}

std::string parentOfJoint(const UrdfRobot& robot, const std::string& joint) {
  for (const UrdfJoint& j : robot.joints) {
    if (j.name == joint) return j.parent;
  }
  return robot.root;
}

// `robot` (no link "table") in `cell`, the project's cell description: its DH base where the
// cell's arm stands, the cell's furniture (the tree outside the cell's arm) around it, and, when
// the robot names no "tcp", the cell's gripper on its flange frame (tool0, else flange).
UrdfRobot standInCell(UrdfRobot robot, const UrdfRobot& cell) {
  const std::set<std::string> cell_arm =
      subtree(cell, branchOf(cell, parentOfJoint(cell, "shoulder_pan_joint")));
  const bool add_gripper = !hasLink(robot, "tcp") && hasLink(cell, "flange");
  const std::string flange = hasLink(robot, "tool0") ? "tool0" : "flange";
  std::set<std::string> gripper;
  if (add_gripper) {
    gripper = subtree(cell, "flange");
    gripper.erase("flange");
  }
  auto taken = [&](const std::string& link) {
    return (!cell_arm.count(link) || gripper.count(link)) && !hasLink(robot, link);
  };
  const Eigen::Isometry3d mount = cell.model.baseInTable() * robot.model.baseInTable().inverse();
  std::vector<UrdfJoint> joints;
  for (UrdfJoint j : cell.joints) {
    if (!taken(j.child)) continue;
    if (gripper.count(j.child) && j.parent == "flange") j.parent = flange;
    joints.push_back(std::move(j));
  }
  // The robot's tree hangs on the cell's root; a gripper joint may hang on the robot's flange,
  // so the robot's joints go before the gripper's (parents first).
  auto first_gripper = std::find_if(joints.begin(), joints.end(),
                                    [&](const UrdfJoint& j) { return gripper.count(j.child) > 0; });
  std::vector<UrdfJoint> arm;
  arm.push_back(UrdfJoint{"cell_to_" + robot.root, UrdfJoint::Type::Fixed, cell.root, robot.root,
                          mount, Eigen::Vector3d::UnitZ()});
  arm.insert(arm.end(), robot.joints.begin(), robot.joints.end());
  joints.insert(first_gripper, arm.begin(), arm.end());
  std::vector<LinkVisual> visuals;
  for (const LinkVisual& v : cell.visuals) {
    if (taken(v.link)) visuals.push_back(v);
  }
  visuals.insert(visuals.end(), robot.visuals.begin(), robot.visuals.end());
  const RobotModel& m = robot.model;
  return UrdfRobot{RobotModel(m.parameters(), mount * m.baseInTable(), m.toolOffset()),
                   std::move(visuals), cell.root, std::move(joints)};
}

}  // namespace

UrdfRobot loadCellRobot(const std::string& arm, const std::filesystem::path& urdf,
                        const std::vector<std::filesystem::path>& mesh_paths) {
  std::vector<std::filesystem::path> search = mesh_paths;
  search.push_back(resourceDirectory());
  UrdfRobot robot = loadUrdfRobot(urdf.empty() ? cellUrdfPath(arm) : urdf, search);
  if (urdf.empty() || hasLink(robot, "table")) return robot;
  return standInCell(std::move(robot), loadUrdfRobot(cellUrdfPath(arm), search));
}

}  // namespace busboy
