// RGB-D frames and their on-disk format, shared by the twin's simulated D455, a recorded real
// camera and perception.
//
// A frame folder holds:
//   color.png    8-bit RGB, row 0 at the top
//   depth.png    16-bit, millimetres along the optical axis (Z), aligned to colour; 0 = no reading
//   camera.json  {"format": "busboy-camera", "version": 1, "width", "height", "fx", "fy", "cx",
//                 "cy" (pixels, principal point in pixel-centre coordinates: the centre of the
//                 top-left pixel is (0, 0)), "depth_unit": "mm", "camera_to_table": 4x4 row-major
//                 (the optical frame, x right, y down, z forward, in the table frame, metres)}
//   scene.json   optional: the true table state at capture (scene file format), from the twin
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "model/cell_parameters.h"
#include "model/table_state.h"

namespace busboy {

class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraIntrinsics {
  int width = 1280;
  int height = 720;
  double fx = 645.7;  // pixels
  double fy = 644.8;
  double cx = 643.0;
  double cy = 361.0;

  friend bool operator==(const CameraIntrinsics&, const CameraIntrinsics&) = default;
};

struct RgbdFrame {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d camera_to_table = Eigen::Isometry3d::Identity();
  std::vector<std::uint8_t> color;      // width * height * 3, RGB
  std::vector<std::uint16_t> depth_mm;  // width * height
  std::optional<TableState> truth;
};

// The D455 of the cell, 0.83 m above the table's centre, looking straight down: optical x along
// the table's x, optical y along the table's -y.
Eigen::Isometry3d overheadCameraPose(const CellParameters& cell = defaultCell());

// Pixel (u, v) of a point in the table frame, or nullopt behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const CameraIntrinsics& k, const Eigen::Isometry3d& camera_to_table,
                                              const Eigen::Vector3d& point_in_table);

// Writes the folder (created if needed); throws FrameError naming the file on failure.
void writeFrame(const std::filesystem::path& dir, const RgbdFrame& frame);
// Writes an 8-bit RGB image (row 0 at the top) as PNG; throws FrameError naming the file.
void writeColourPng(const std::filesystem::path& file, int width, int height, const std::vector<std::uint8_t>& rgb);

// Reads and checks a folder: sizes, intrinsics against the images, depth present.
RgbdFrame readFrame(const std::filesystem::path& dir);

}  // namespace busboy
