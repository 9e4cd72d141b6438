// The overhead D455 itself, through Intel's librealsense2: colour 1280 x 720 RGB8 and depth Z16
// aligned to colour (rs2::align), the colour stream's factory intrinsics, the pose from the cell
// file. librealsense2 is not a Debian package (Intel ships it); busboy builds this camera only
// when CMake finds `realsense2`, and realsenseAvailable() says whether this build has it.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "common/result.h"
#include "devices/devices.h"

namespace busboy {

struct RealsenseOptions {
  std::string serial;  // empty: the first RealSense found
  int width = 1280;
  int height = 720;
  int fps = 30;
  Eigen::Isometry3d camera_to_table = Eigen::Isometry3d::Identity();  // the colour camera's pose
};

// Whether this build was made with librealsense2.
bool realsenseAvailable();

// The camera, streaming; refused with the reason: no librealsense2 in this build, no device (or
// not the one with that serial), a stream the device cannot give.
Result<std::shared_ptr<Camera>> openRealsenseCamera(const RealsenseOptions& options);

}  // namespace busboy
