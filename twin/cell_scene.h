// The cell as an OpenSceneGraph scene: every link of the URDF with its mesh, posed from joint
// values, and the tableware of a table state with stacks nested at their heights. Meshes come
// through assimp (MeshLibrary); tableware meshes from resources/meshes/tableware.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include "kinematics/urdf_robot.h"
#include "mesh_library.h"
#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "planning/action.h"

namespace busboy {

// Node masks: the simulated camera renders the cell only, the console's views the overlays too.
inline constexpr unsigned kCellMask = 0x1;
inline constexpr unsigned kOverlayMask = 0x2;
// The cell's shiny metal (the utensils), rendered alone for the simulated D455's dropouts.
inline constexpr unsigned kMetalMask = 0x4;

// A tableware item as drawn: its mesh ("cup", "bowl", "fork", "spoon") and the pose of the
// mesh's frame (the item's underside centre, x along a utensil's axis) in the table frame.
struct PlacedItem {
  std::string id;
  std::string mesh;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// Every item of a table state where it stands, stacks nested at their heights.
std::vector<PlacedItem> placeItems(const TableState& state, const TablewareDimensions& dims);

class CellScene {
 public:
  // tableware_dir holds the utensils' meshes, fork.obj, spoon.obj and their other shapes
  // (twin/utensil_shapes.h; TwinError when one is missing); cups and bowls are made from the
  // cell's tableware catalogue (twin/dish_mesh.h).
  CellScene(UrdfRobot robot, const CellParameters& cell,
            const std::filesystem::path& tableware_dir);
  CellScene(const CellScene&) = delete;
  CellScene& operator=(const CellScene&) = delete;
  CellScene(CellScene&&) = delete;
  CellScene& operator=(CellScene&&) = delete;
  ~CellScene() = default;

  osg::Group* root() const { return root_.get(); }
  const UrdfRobot& robot() const { return robot_; }

  // Poses the arm (rad) and opens the fingers to gripper_width (m, 0 to the stroke).
  void setArm(const JointVector& q, double gripper_width);
  const JointVector& arm() const { return arm_; }
  // Replaces the tableware with `state`'s.
  void setTable(const TableState& state);
  // Replaces the tableware with items at arbitrary poses (carried by the gripper, in the bin).
  void setItems(const std::vector<PlacedItem>& items);
  // Draws every fork and spoon in a shape of real cutlery chosen per item from `seed`
  // (twin/utensil_shapes.h); 0, the default, draws the plain 0.17 m shapes.
  void setUtensilShapeSeed(std::uint64_t seed);
  // Lays `node` (a calibration board, twin/charuco_texture.h) on the table, seen by the simulated
  // camera, in place of the one laid before; nullptr takes it away.
  void setTableDecal(osg::ref_ptr<osg::Node> node);
  // Draws these items in the highlight colour (an empty list clears it).
  void highlight(const std::vector<std::string>& ids);
  // Overlays of a planned action: a ghost gripper at every grasp and pick, an arrow along a
  // pull, a marker where a stack is placed. Not seen by the simulated camera.
  void showPlan(const Action& action);
  // The same overlays added to those already shown (a whole plan, step by step).
  void addPlan(const Action& action);
  void clearPlan();
  unsigned overlayCount() const { return overlays_->getNumChildren(); }
  // The pose of a link in the table frame as the scene graph holds it (for checks).
  Eigen::Isometry3d linkPose(const std::string& link) const;

 private:
  UrdfRobot robot_;
  CellParameters cell_;
  MeshLibrary meshes_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> tableware_;
  osg::ref_ptr<osg::Group> overlays_;
  osg::ref_ptr<osg::Node> ghost_gripper_;
  osg::ref_ptr<osg::Node> table_decal_;
  std::vector<std::string> highlighted_;
  std::vector<PlacedItem> items_;
  std::map<std::string, osg::ref_ptr<osg::MatrixTransform>> links_;
  std::map<std::string, osg::ref_ptr<osg::Node>> tableware_meshes_;
  JointVector arm_{};
  std::uint64_t utensil_shape_seed_ = 0;

  osg::ref_ptr<osg::Node> makeGhostGripper();
};

osg::Matrixd toOsg(const Eigen::Isometry3d& pose);
Eigen::Isometry3d fromOsg(const osg::Matrixd& matrix);

}  // namespace busboy
