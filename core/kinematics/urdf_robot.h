// Loading the cell's robot from a URDF with urdfdom into the immutable RobotModel.
//
// The URDF must hold a UR chain by its usual joint names (shoulder_pan_joint ... wrist_3_joint),
// revolute, from its root to the flange frame, with no other moving joint on the way. The joint
// origins and axes may use any convention: the DH parameters, the base (DH frame 0 in the root's
// frame) and the flange come from the chain's geometry at zero (kinematics/dh_from_chain.h), and
// a chain that is not a UR's is refused saying which joints differ and how. Two forms are known:
// - the project's own (resources/make_cell_description.py): a link "flange" with z out of the
//   flange and a fixed link "tcp" on it, on the flange's z axis, that sets the tool offset;
// - the official ur_description's (xacro output): its "flange" has x out of the flange, so its
//   "tool0" is the flange frame; a link "tcp" below tool0 sets the tool offset, else the cell's
//   gripper (CellParameters::tcp_offset) is assumed.
// The model comes out in the URDF root's frame (the table frame for the cell).
// Every mesh a visual names must exist: relative paths resolve against the URDF's folder and then
// each search-path entry, `package://NAME/rest` against each entry as ENTRY/rest and
// ENTRY/NAME/rest, then against a folder NAME holding the URDF, so the official UR description's
// meshes resolve too.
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
  std::filesystem::path mesh;                                // resolved, existing file
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // mesh frame in the link frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // the URDF's mesh scale (mm meshes: 0.001)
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
std::map<std::string, Eigen::Isometry3d> linkPoses(
    const UrdfRobot& robot, const std::map<std::string, double>& joint_values);
// The values of the six arm joints by their URDF names.
std::map<std::string, double> armJointValues(const JointVector& q);

// Resolves a URDF mesh reference; throws UrdfError naming what was searched when none exists.
std::filesystem::path resolveMeshPath(const std::string& reference,
                                      const std::filesystem::path& urdf_dir,
                                      const std::vector<std::filesystem::path>& search_path);

// Throws UrdfError("<file>: <element>: <what>") for an unreadable or malformed file, a missing
// joint or link, a chain that is not a UR's, or a missing mesh.
UrdfRobot loadUrdfRobot(const std::filesystem::path& urdf,
                        const std::vector<std::filesystem::path>& mesh_search_path = {});

// The folder of the URDFs, meshes and cell files, found in this order:
//   1. $BUSBOY_RESOURCES, when set;
//   2. share/busboy beside the running program's bin/ folder (<prefix>/bin/busboy ->
//      <prefix>/share/busboy), where the package installs them; relative to the program rather
//      than a fixed /usr, so that a package unpacked anywhere (dpkg -x) finds its own;
//   3. the source tree's resources/, for programs run from the build tree.
std::filesystem::path resourceDirectory();
// resources/urdf/<arm>_cell.urdf for "ur5" or "ur5e".
std::filesystem::path cellUrdfPath(const std::string& arm = "ur5");
// The cell's robot as every tool loads it: `urdf` when given, else the project's cell for `arm`;
// meshes are searched in `mesh_paths`, then in the project's resources. A `urdf` with no link
// "table" (a robot alone, the official description's say) stands in the project's cell for `arm`:
// its DH base where the cell's arm stands, the cell's table, bin and camera around it, and the
// cell's gripper on its flange frame unless it names a "tcp" of its own.
UrdfRobot loadCellRobot(const std::string& arm = "ur5", const std::filesystem::path& urdf = {},
                        const std::vector<std::filesystem::path>& mesh_paths = {});

}  // namespace busboy
