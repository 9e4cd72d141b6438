#include "perception/height_map.h"

#include <cmath>
#include <limits>

namespace busboy {

std::optional<Eigen::Vector3d> backProject(const RgbdFrame& frame, int u, int v) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::uint16_t mm =
      frame.depth_mm[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                     static_cast<std::size_t>(u)];
  if (mm == 0) return std::nullopt;
  return pointAtDepth(frame, u, v, mm * 0.001);
}

Eigen::Vector3d pointAtDepth(const RgbdFrame& frame, double u, double v, double z) {
  const CameraIntrinsics& k = frame.intrinsics;
  return frame.camera_to_table * Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z);
}

std::optional<double> depthAtHeight(const RgbdFrame& frame, double u, double v, double height) {
  const CameraIntrinsics& k = frame.intrinsics;
  const Eigen::Vector3d ray =
      frame.camera_to_table.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  if (!(ray.z() < -1e-6)) return std::nullopt;
  const double z = (height - frame.camera_to_table.translation().z()) / ray.z();
  if (!(z > 0.0)) return std::nullopt;
  return z;
}

HeightMap::HeightMap(const RgbdFrame& frame, const TableSize& table, double cell)
    : cell_(cell), x0_(-0.5 * table.x), y0_(-0.5 * table.y) {
  const CameraIntrinsics& k = frame.intrinsics;
  if (!(cell > 0.0)) throw FrameError("height map: the cell size must be positive");
  if (frame.depth_mm.size() !=
      static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height)) {
    throw FrameError("height map: the depth image does not match " + std::to_string(k.width) +
                     " x " + std::to_string(k.height));
  }
  columns_ = static_cast<int>(std::ceil(table.x / cell));
  rows_ = static_cast<int>(std::ceil(table.y / cell));
  constexpr float kUnseen = -std::numeric_limits<float>::infinity();
  height_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), kUnseen);
  // The point of pixel (u, v) at depth z is z * ray(u, v) + t, and the ray is linear in u and v:
  // ray = R * ((u - cx) / fx, (v - cy) / fy, 1). One multiply-add per coordinate and pixel.
  const Eigen::Matrix3d& rotation = frame.camera_to_table.linear();
  const Eigen::Vector3d t = frame.camera_to_table.translation();
  const Eigen::Vector3d du = rotation.col(0) / k.fx;
  const double inverse_cell = 1.0 / cell;
  for (int v = 0; v < k.height; ++v) {
    const Eigen::Vector3d row_ray =
        rotation.col(1) * ((v - k.cy) / k.fy) + rotation.col(2) - du * k.cx;
    const std::uint16_t* depth =
        frame.depth_mm.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width);
    for (int u = 0; u < k.width; ++u) {
      if (depth[u] == 0) continue;
      const double z = depth[u] * 0.001;
      const double px = z * (row_ray.x() + du.x() * u) + t.x();
      const double py = z * (row_ray.y() + du.y() * u) + t.y();
      const int c = static_cast<int>(std::floor((px - x0_) * inverse_cell));
      const int r = static_cast<int>(std::floor((py - y0_) * inverse_cell));
      if (c < 0 || r < 0 || c >= columns_ || r >= rows_) continue;
      const float pz = static_cast<float>(z * (row_ray.z() + du.z() * u) + t.z());
      float& h = height_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) +
                         static_cast<std::size_t>(c)];
      h = std::max(h, pz);
    }
  }
  for (float& h : height_) {
    if (h == kUnseen) h = std::numeric_limits<float>::quiet_NaN();
  }
}

std::optional<double> HeightMap::at(int column, int row) const {
  if (column < 0 || row < 0 || column >= columns_ || row >= rows_) return std::nullopt;
  const float h = height_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                          static_cast<std::size_t>(column)];
  if (std::isnan(h)) return std::nullopt;
  return h;
}

std::optional<double> HeightMap::heightAt(double x, double y) const {
  return at(static_cast<int>(std::floor((x - x0_) / cell_)),
            static_cast<int>(std::floor((y - y0_) / cell_)));
}

Eigen::Vector2d HeightMap::cellCentre(int column, int row) const {
  return {x0_ + (column + 0.5) * cell_, y0_ + (row + 0.5) * cell_};
}

std::optional<int> HeightMap::cellIndex(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - x0_) / cell_));
  const int r = static_cast<int>(std::floor((y - y0_) / cell_));
  if (c < 0 || r < 0 || c >= columns_ || r >= rows_) return std::nullopt;
  return r * columns_ + c;
}

void HeightMap::markMetal(int index, float height) {
  if (metal_.empty()) metal_.assign(height_.size(), 0);
  const auto i = static_cast<std::size_t>(index);
  metal_.at(i) = 1;
  if (std::isnan(height_[i]) || height_[i] < height) height_[i] = height;
}

double HeightMap::coverage() const {
  std::size_t seen = 0;
  for (const float h : height_) seen += std::isnan(h) ? 0 : 1;
  return height_.empty() ? 0.0 : static_cast<double>(seen) / static_cast<double>(height_.size());
}

}  // namespace busboy
