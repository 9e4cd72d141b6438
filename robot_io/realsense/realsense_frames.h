// A RealSense frame pair turned into busboy's RgbdFrame: the colour stream (RGB8) and the depth
// stream aligned to it (Z16, as rs2::align gives it), each with its row stride, and the device's
// depth scale. Pure, so it is tested without the SDK or a camera.
//
// Units: depth units * depth_scale is metres along the optical axis; busboy's frames hold
// millimetres, 0 for no reading (as the SDK's 0). Frames: camera_to_table is the colour camera's
// optical frame (x right, y down, z forward) in the table frame, from the cell file's calibration.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Geometry>

#include "model/camera_frame.h"

namespace busboy {

struct RealsenseImages {
  const std::uint8_t* colour = nullptr;  // RGB8, rows of colour_stride bytes
  std::size_t colour_stride = 0;
  const std::uint16_t* depth = nullptr;  // Z16 aligned to colour, rows of depth_stride bytes
  std::size_t depth_stride = 0;
  double depth_scale = 0.001;  // m per depth unit (the D455's default is 1 mm)
};

// Throws std::invalid_argument naming what is wrong: a missing image, a stride shorter than a
// row, a depth scale that is not positive, or a reading beyond 65.535 m.
RgbdFrame frameFromRealsense(const RealsenseImages& images, const CameraIntrinsics& intrinsics,
                             const Eigen::Isometry3d& camera_to_table);

}  // namespace busboy
