// The simulated RealSense D455: colour 1280 x 720 and depth aligned to it, rendered from the
// cell scene with the camera's intrinsics, depth linearised from the depth buffer to uint16
// millimetres along the optical axis. Noise, seeded and switchable: depth with an RMS of
// Z^2 * depth_noise_factor / fx (about 0.9 mm at 0.83 m for the D455's 0.08 / 0.095 m), and mild
// Gaussian colour noise. With the D455's artefacts on (twin/d455_artifacts.h) the depth is
// rendered from the left imager and goes through active stereo's effects and the SDK's align; the
// noise then acts on disparity (the same RMS at every depth as the formula above).
#pragma once

#include <Eigen/Geometry>

#include "cell_scene.h"
#include "common/rng.h"
#include "d455_artifacts.h"
#include "offscreen_renderer.h"
#include "perception/rgbd_frame.h"

namespace busboy {

struct CameraNoise {
  bool enabled = true;
  double depth_noise_factor = 0.08 / 0.095;  // subpixel disparity RMS / baseline (1/m)
  double colour_sigma = 2.0;                 // per channel, 8-bit levels
};

class SimulatedCamera {
 public:
  SimulatedCamera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& camera_to_table,
                  CameraNoise noise = {}, double near_m = 0.1, double far_m = 3.0);
  SimulatedCamera(const SimulatedCamera&) = delete;
  SimulatedCamera& operator=(const SimulatedCamera&) = delete;
  SimulatedCamera(SimulatedCamera&&) = delete;
  SimulatedCamera& operator=(SimulatedCamera&&) = delete;
  ~SimulatedCamera() = default;

  // Renders and reads back a frame, stamped with the time of capture.
  RgbdFrame capture(const CellScene& scene, Rng& rng);
  // The render and read-back alone (no conversion), for timing; the colour camera's view.
  RenderedImage renderRaw(const CellScene& scene);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const Eigen::Isometry3d& pose() const { return camera_to_table_; }
  void setNoise(const CameraNoise& noise) { noise_ = noise; }
  const D455Artifacts& artifacts() const { return artifacts_; }
  void setArtifacts(const D455Artifacts& artifacts) { artifacts_ = artifacts; }

 private:
  CameraIntrinsics intrinsics_;
  Eigen::Isometry3d camera_to_table_;
  CameraNoise noise_;
  D455Artifacts artifacts_;
  double near_;
  double far_;
  OffscreenRenderer renderer_;
  // Standard normal samples drawn once; each frame walks them from a random start with a random
  // odd stride, so per-pixel noise costs a table read instead of a Box-Muller draw.
  std::vector<float> normals_;

  RgbdFrame captureThroughStereo(const CellScene& scene, Rng& rng);
  void addColourNoise(RgbdFrame& frame, Rng& rng) const;
};

// The world-to-eye view matrix of a camera whose optical frame (x right, y down, z forward) is
// at `camera_to_table`.
osg::Matrixd opticalViewMatrix(const Eigen::Isometry3d& camera_to_table);

}  // namespace busboy
