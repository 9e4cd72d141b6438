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

namespace busboy {

class CellScene {
 public:
  // tableware_dir holds cup.obj, bowl.obj, fork.obj and spoon.obj (TwinError when one is missing).
  CellScene(UrdfRobot robot, const CellParameters& cell, const std::filesystem::path& tableware_dir);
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
  // The pose of a link in the table frame as the scene graph holds it (for checks).
  Eigen::Isometry3d linkPose(const std::string& link) const;

 private:
  UrdfRobot robot_;
  CellParameters cell_;
  MeshLibrary meshes_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> tableware_;
  std::map<std::string, osg::ref_ptr<osg::MatrixTransform>> links_;
  std::map<std::string, osg::ref_ptr<osg::Node>> tableware_meshes_;
  JointVector arm_{};
};

osg::Matrixd toOsg(const Eigen::Isometry3d& pose);
Eigen::Isometry3d fromOsg(const osg::Matrixd& matrix);

}  // namespace busboy
