#include "camera_rig.h"

#include "execution/cell_motion.h"

namespace busboy {

CameraRig::CameraRig(const CameraRigOptions& o, const CellParameters& cell) {
  UrdfRobot robot = loadCellRobot(o.arm, o.urdf, o.mesh_paths);
  const CellMotion motion(robot.model, cell);
  scene_ = std::make_unique<CellScene>(std::move(robot), cell,
                                       resourceDirectory() / "meshes" / "tableware");
  scene_->setArm(motion.home(), cell.gripper.max_opening);
  scene_->setUtensilShapeSeed(o.utensil_shape_seed);
  camera_ = std::make_unique<SimulatedCamera>(o.intrinsics.value_or(CameraIntrinsics{}),
                                              o.camera_to_table.value_or(overheadCameraPose(cell)),
                                              CameraNoise{o.noise});
  camera_->setArtifacts(o.artifacts);
}

CameraRig::~CameraRig() = default;

RgbdFrame CameraRig::shoot(const TableState& truth, Rng& rng) {
  scene_->setTable(truth);
  return camera_->capture(*scene_, rng);
}

RgbdFrame CameraRig::shootWithDecal(const TableState& truth, osg::ref_ptr<osg::Node> decal,
                                    Rng& rng) {
  scene_->setTableDecal(std::move(decal));
  RgbdFrame frame = shoot(truth, rng);
  scene_->setTableDecal(nullptr);
  return frame;
}

void CameraRig::setUtensilShapeSeed(std::uint64_t seed) { scene_->setUtensilShapeSeed(seed); }

std::shared_ptr<TwinCamera> CameraRig::camera(std::uint64_t seed) {
  return std::make_shared<TwinCamera>(*scene_, *camera_, seed);
}

}  // namespace busboy
