// The on-disk format of RGB-D frames (model/camera_frame.h), shared by the twin's simulated D455, a
// recorded real camera and perception.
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
#include <nlohmann/json.hpp>

#include "model/camera_frame.h"
#include "model/table_state.h"

namespace busboy {

class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The frame's camera.json: its intrinsics and pose, without the images.
nlohmann::json cameraJson(const RgbdFrame& frame);

// Writes the folder (created if needed); throws FrameError naming the file on failure.
// `truth`, where given, is written as scene.json (the twin's frames carry it; a camera's do not).
void writeFrame(const std::filesystem::path& dir, const RgbdFrame& frame,
                const TableState* truth = nullptr,
                const TablewareDimensions& dims = defaultCell().tableware);
// Writes an 8-bit RGB image (row 0 at the top) as PNG; throws FrameError naming the file.
void writeColourPng(const std::filesystem::path& file, int width, int height,
                    const std::vector<std::uint8_t>& rgb);

// Reads and checks a folder: sizes, intrinsics against the images, depth present.
RgbdFrame readFrame(const std::filesystem::path& dir);
// The folder's scene.json, if it has one: the true table state at capture.
std::optional<TableState> readFrameTruth(const std::filesystem::path& dir);

}  // namespace busboy
