// An RGB-D frame as a camera gives it: colour, depth aligned to colour, the intrinsics and where
// the camera was. Shared by the Camera device interface (devices/devices.h), perception and the
// frame files (perception/rgbd_frame.h); below both so neither depends on the other.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "model/cell_parameters.h"

namespace busboy {

struct CameraIntrinsics {
  int width = 1280;
  int height = 720;
  double fx = 645.7;  // pixels
  double fy = 644.8;
  double cx = 643.0;  // principal point, pixel-centre coordinates
  double cy = 361.0;

  friend bool operator==(const CameraIntrinsics&, const CameraIntrinsics&) = default;
};

struct RgbdFrame {
  CameraIntrinsics intrinsics;
  // The optical frame (x right, y down, z forward) in the table frame, metres.
  Eigen::Isometry3d camera_to_table = Eigen::Isometry3d::Identity();
  std::vector<std::uint8_t> color;      // width * height * 3, RGB, row 0 at the top
  std::vector<std::uint16_t> depth_mm;  // width * height, millimetres along z; 0 = no reading
  // When the camera took it (steady clock: ages and timeouts); default for a frame read from disk.
  std::chrono::steady_clock::time_point captured_at{};
};

// The D455 of the cell, 0.83 m above the table's centre, looking straight down: optical x along
// the table's x, optical y along the table's -y.
Eigen::Isometry3d overheadCameraPose(const CellParameters& cell = defaultCell());

// Rec. 601 luma of an RGB pixel, 0 (black) to 1 (white).
inline double rec601Luma(const std::uint8_t* rgb) {
  return (0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]) / 255.0;
}

// Pixel (u, v) of a point in the table frame, or nullopt behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const CameraIntrinsics& k,
                                              const Eigen::Isometry3d& camera_to_table,
                                              const Eigen::Vector3d& point_in_table);

}  // namespace busboy
