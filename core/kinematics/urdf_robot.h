// Loading the cell's robot from a URDF with urdfdom into the immutable RobotModel.
//
// The URDF must hold the UR chain by its usual joint names (shoulder_pan_joint ... wrist_3_joint),
// revolute about z, with each joint origin in the DH form xyz="a 0 d" rpy="alpha 0 0" (the form
// the closed-form inverse kinematics relies on), a fixed link "flange" after wrist_3_link and a
// fixed link "tcp" after the flange. The base's pose is read from the chain of fixed joints above
// base_link, so the model comes out in the URDF root's frame (the table frame for the cell).
// Every mesh a visual names must exist: relative paths resolve against the URDF's folder and then
// each search-path entry, `package://NAME/rest` against each entry as ENTRY/rest and ENTRY/NAME/rest,
// so a user can point busboy at the official UR description's meshes too.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/robot_model.h"

namespace busboy {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkVisual {
  std::string link;
  std::filesystem::path mesh;  // resolved, existing file
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // mesh frame in the link frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();           // the URDF's mesh scale (mm meshes: 0.001)
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1.0};
};

// One joint of the description's tree, for posing every link (fingers, fixed parts) in the twin.
struct UrdfJoint {
  enum class Type { Fixed, Revolute, Prismatic };
  std::string name;
  Type type = Type::Fixed;
  std::string parent;
  std::string child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at zero, in the parent's
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

struct UrdfRobot {
  RobotModel model;
  std::vector<LinkVisual> visuals;
  std::string root;               // the tree's root link (the table frame for the cell)
  std::vector<UrdfJoint> joints;  // parents before children
};

// Every link's pose in the root frame, for joint values by name (missing joints at 0).
std::map<std::string, Eigen::Isometry3d> linkPoses(const UrdfRobot& robot,
                                                   const std::map<std::string, double>& joint_values);
// The values of the six arm joints by their URDF names.
std::map<std::string, double> armJointValues(const JointVector& q);

// Resolves a URDF mesh reference; throws UrdfError naming what was searched when none exists.
std::filesystem::path resolveMeshPath(const std::string& reference, const std::filesystem::path& urdf_dir,
                                      const std::vector<std::filesystem::path>& search_path);

// Throws UrdfError("<file>: <element>: <what>") for an unreadable or malformed file, a missing
// joint or link, a joint not in the UR form, or a missing mesh.
UrdfRobot loadUrdfRobot(const std::filesystem::path& urdf,
                        const std::vector<std::filesystem::path>& mesh_search_path = {});

// The project's resources/ folder: $BUSBOY_RESOURCES when set, else the source tree's copy.
std::filesystem::path resourceDirectory();
// resources/urdf/<arm>_cell.urdf for "ur5" or "ur5e".
std::filesystem::path cellUrdfPath(const std::string& arm = "ur5");
// The cell's robot as every tool loads it: `urdf` when given, else the project's cell for `arm`;
// meshes are searched in `mesh_paths`, then in the project's resources.
UrdfRobot loadCellRobot(const std::string& arm = "ur5", const std::filesystem::path& urdf = {},
                        const std::vector<std::filesystem::path>& mesh_paths = {});

}  // namespace busboy
