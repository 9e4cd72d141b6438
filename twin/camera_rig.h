// The twin's overhead D455 as one object: the cell scene (arm parked at home above the bin, out
// of the camera's view of the table) and the simulated camera looking at it. Shoots the frame the
// real camera would give of a table state. One rig per thread: it owns a GL context.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "cell_scene.h"
#include "common/rng.h"
#include "kinematics/urdf_robot.h"
#include "model/table_state.h"
#include "simulated_camera.h"
#include "twin_camera.h"

namespace busboy {

struct CameraRigOptions {
  std::filesystem::path urdf;  // empty: the project's cell for `arm`
  std::string arm = "ur5";
  std::vector<std::filesystem::path> mesh_paths;  // searched before the project's resources
  bool noise = true;                              // the D455's depth and colour noise
  D455Artifacts artifacts{};                      // active stereo's artefacts (off by default)
  std::uint64_t utensil_shape_seed =
      0;  // 0: plain utensils; else shapes per item (utensil_shapes.h)
  // Where the camera is and how it sees (a cell file's); unset: the D455's factory intrinsics
  // and the design's overhead pose at the cell's camera height.
  std::optional<CameraIntrinsics> intrinsics;
  std::optional<Eigen::Isometry3d>
      camera_to_table;  // the colour camera's optical frame in the table frame
};

class CameraRig {
 public:
  // Throws what loading the URDF or the meshes, or making the GL context, throws.
  explicit CameraRig(const CameraRigOptions& options = {},
                     const CellParameters& cell = defaultCell());
  CameraRig(const CameraRig&) = delete;
  CameraRig& operator=(const CameraRig&) = delete;
  CameraRig(CameraRig&&) = delete;
  CameraRig& operator=(CameraRig&&) = delete;
  ~CameraRig();

  // The frame of `truth`, with noise drawn from `rng`.
  RgbdFrame shoot(const TableState& truth, Rng& rng);
  // The rig as a Camera device, its noise seeded with `seed`; it shows what setTruth last set.
  // The rig must outlive it.
  std::shared_ptr<TwinCamera> camera(std::uint64_t seed);
  // The frame of `truth` with `decal` lying on the table (a calibration board), which is taken
  // away again after.
  RgbdFrame shootWithDecal(const TableState& truth, osg::ref_ptr<osg::Node> decal, Rng& rng);
  // The utensils' shapes from now on (twin/utensil_shapes.h).
  void setUtensilShapeSeed(std::uint64_t seed);

 private:
  std::unique_ptr<CellScene> scene_;
  std::unique_ptr<SimulatedCamera> camera_;
};

}  // namespace busboy
