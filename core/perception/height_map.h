// Depth turned into the table frame. Positions come from the measured 3D points, not from the
// colour image, so a rim seen at the table's edge lands where it is (a rim back-projected as if
// it lay on the table would be off by centimetres there: parallax).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "model/cell_parameters.h"
#include "perception/rgbd_frame.h"

namespace busboy {

// The table-frame point (m) seen at pixel (u, v) with a depth reading, or nullopt for 0.
std::optional<Eigen::Vector3d> backProject(const RgbdFrame& frame, int u, int v);
// The table-frame point on pixel (u, v)'s ray at depth z (m along the optical axis).
Eigen::Vector3d pointAtDepth(const RgbdFrame& frame, double u, double v, double z);
// The depth (m along the optical axis) at which pixel (u, v)'s ray meets the table-frame plane
// z = height, or nullopt where the ray does not go down to it.
std::optional<double> depthAtHeight(const RgbdFrame& frame, double u, double v, double height);

// A top-down raster over the table of the highest point seen in each cell.
class HeightMap {
 public:
  // cell: the raster's resolution in m. Throws FrameError for a frame whose sizes do not agree.
  HeightMap(const RgbdFrame& frame, const TableSize& table, double cell = 0.002);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double cell() const { return cell_; }
  // Height (m above the table top) of cell (column, row), or nullopt where nothing was seen.
  std::optional<double> at(int column, int row) const;
  // Height at the table point (x, y), or nullopt outside the table or where nothing was seen.
  std::optional<double> heightAt(double x, double y) const;
  // The table point at a cell's centre.
  Eigen::Vector2d cellCentre(int column, int row) const;
  // Every cell's height, row-major (index row * columns + column), NaN where nothing was seen.
  const std::vector<float>& heights() const { return height_; }
  // The share of cells that something was seen in.
  double coverage() const;
  // The index (row * columns + column) of the cell holding table point (x, y), or nullopt outside.
  std::optional<int> cellIndex(double x, double y) const;
  // Marks a cell as showing metal in the colour image (perception/metal_pixels.h) and raises it
  // to at least `height` (m): metal there is an object even where depth reads it no higher than
  // the table's noise.
  void markMetal(int index, float height);
  bool metal(int index) const { return !metal_.empty() && metal_[static_cast<std::size_t>(index)]; }

 private:
  double cell_;
  double x0_;
  double y0_;
  int columns_;
  int rows_;
  std::vector<float> height_;        // NaN where unseen, row-major, row 0 at y0
  std::vector<std::uint8_t> metal_;  // empty until a cell is marked
};

}  // namespace busboy
