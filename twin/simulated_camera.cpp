#include "simulated_camera.h"

#include <algorithm>
#include <cmath>

namespace busboy {

osg::Matrixd opticalViewMatrix(const Eigen::Isometry3d& camera_to_table) {
  // The OpenGL eye looks along -z with y up: the optical frame with y and z flipped.
  Eigen::Isometry3d eye = camera_to_table;
  eye.linear() = camera_to_table.linear() * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return toOsg(eye.inverse());
}

SimulatedCamera::SimulatedCamera(const CameraIntrinsics& intrinsics,
                                 const Eigen::Isometry3d& camera_to_table, CameraNoise noise,
                                 double near_m, double far_m)
    : intrinsics_(intrinsics),
      camera_to_table_(camera_to_table),
      noise_(noise),
      near_(near_m),
      far_(far_m),
      renderer_(intrinsics.width, intrinsics.height) {
  Rng table_rng(0x5eed0f4455ULL);
  normals_.resize(std::size_t{1} << 16);
  for (float& n : normals_) n = static_cast<float>(table_rng.normal());
}

RenderedImage SimulatedCamera::renderRaw(const CellScene& scene) {
  const CameraIntrinsics& k = intrinsics_;
  return renderer_.render(scene.root(), opticalViewMatrix(camera_to_table_),
                          pinholeProjection(k.width, k.height, k.fx, k.fy, k.cx, k.cy, near_, far_),
                          kCellMask);
}

RgbdFrame SimulatedCamera::captureThroughStereo(const CellScene& scene, Rng& rng) {
  const CameraIntrinsics& k = intrinsics_;
  const osg::Matrixd projection =
      pinholeProjection(k.width, k.height, k.fx, k.fy, k.cx, k.cy, near_, far_);
  // The left imager: the colour camera's pose moved back by the colour camera's offset.
  Eigen::Isometry3d left = camera_to_table_;
  if (artifacts_.align_to_colour)
    left = camera_to_table_ * Eigen::Translation3d(-artifacts_.colour_offset_x, 0.0, 0.0);
  RenderedImage colour =
      renderer_.render(scene.root(), opticalViewMatrix(camera_to_table_), projection, kCellMask);
  const RenderedImage depth =
      renderer_.render(scene.root(), opticalViewMatrix(left), projection, kCellMask);
  const RenderedImage metal =
      renderer_.render(scene.root(), opticalViewMatrix(left), projection, kMetalMask);
  StereoViews views;
  views.intrinsics = k;
  views.depth_z.resize(depth.depth.size());
  views.metal.resize(depth.depth.size());
  for (std::size_t i = 0; i < depth.depth.size(); ++i) {
    if (depth.depth[i] >= 1.0f) continue;
    const double z = linearDepth(depth.depth[i], near_, far_);
    views.depth_z[i] = static_cast<float>(z);
    // Metal where the metal alone is drawn at the depth the whole scene shows.
    views.metal[i] =
        metal.depth[i] < 1.0f && std::abs(linearDepth(metal.depth[i], near_, far_) - z) < 0.002;
  }
  views.colour = &colour.color;
  const double disparity_sigma =
      noise_.enabled ? noise_.depth_noise_factor * artifacts_.baseline : 0.0;
  RgbdFrame frame;
  frame.intrinsics = k;
  frame.camera_to_table = camera_to_table_;
  frame.depth_mm = applyD455Artifacts(artifacts_, std::move(views), disparity_sigma, rng.next());
  frame.color = std::move(colour.color);
  addColourNoise(frame, rng);
  frame.captured_at = std::chrono::steady_clock::now();
  return frame;
}

void SimulatedCamera::addColourNoise(RgbdFrame& frame, Rng& rng) const {
  if (!noise_.enabled || noise_.colour_sigma <= 0.0) return;
  const std::size_t mask = normals_.size() - 1;
  std::size_t at = rng.below(normals_.size());
  const std::size_t stride = 2 * rng.below(normals_.size() / 2) + 1;
  for (std::uint8_t& c : frame.color) {
    at = (at + stride) & mask;
    c = static_cast<std::uint8_t>(
        std::clamp(c + normals_[at] * noise_.colour_sigma + 0.5, 0.0, 255.0));
  }
}

RgbdFrame SimulatedCamera::capture(const CellScene& scene, Rng& rng) {
  if (artifacts_.enabled) return captureThroughStereo(scene, rng);
  RenderedImage image = renderRaw(scene);
  RgbdFrame frame;
  frame.intrinsics = intrinsics_;
  frame.camera_to_table = camera_to_table_;
  frame.color = std::move(image.color);
  frame.depth_mm.resize(image.depth.size());
  const bool noisy = noise_.enabled;
  const std::size_t mask = normals_.size() - 1;
  std::size_t at = rng.below(normals_.size());
  const std::size_t stride = 2 * rng.below(normals_.size() / 2) + 1;
  const auto next_normal = [&] {
    at = (at + stride) & mask;
    return static_cast<double>(normals_[at]);
  };
  const double depth_factor = noise_.depth_noise_factor / intrinsics_.fx;
  const std::size_t row_length = static_cast<std::size_t>(intrinsics_.width);
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    // A fresh start every row, so the table's period never lines up into a pattern.
    if (noisy && i % row_length == 0) at = rng.below(normals_.size());
    if (image.depth[i] >= 1.0f) {
      frame.depth_mm[i] = 0;  // nothing there: no reading
      continue;
    }
    double z = linearDepth(image.depth[i], near_, far_);
    if (noisy) z += next_normal() * z * z * depth_factor;
    frame.depth_mm[i] = static_cast<std::uint16_t>(std::clamp(z * 1000.0 + 0.5, 0.0, 65535.0));
  }
  if (noisy && noise_.colour_sigma > 0.0) {
    for (std::uint8_t& c : frame.color) {
      c = static_cast<std::uint8_t>(
          std::clamp(c + next_normal() * noise_.colour_sigma + 0.5, 0.0, 255.0));
    }
  }
  frame.captured_at = std::chrono::steady_clock::now();
  return frame;
}

}  // namespace busboy
