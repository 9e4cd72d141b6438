#include "realsense/realsense_frames.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace busboy {

RgbdFrame frameFromRealsense(const RealsenseImages& in, const CameraIntrinsics& k,
                             const Eigen::Isometry3d& camera_to_table) {
  if (k.width <= 0 || k.height <= 0)
    throw std::invalid_argument("realsense frame: the intrinsics have no size");
  const auto width = static_cast<std::size_t>(k.width);
  const auto height = static_cast<std::size_t>(k.height);
  if (!in.colour || !in.depth)
    throw std::invalid_argument("realsense frame: the colour or the depth image is missing");
  if (in.colour_stride < 3 * width) {
    throw std::invalid_argument(
        "realsense frame: colour rows of " + std::to_string(in.colour_stride) + " bytes, " +
        std::to_string(3 * width) + " needed for RGB8 at width " + std::to_string(width));
  }
  if (in.depth_stride < 2 * width) {
    throw std::invalid_argument(
        "realsense frame: depth rows of " + std::to_string(in.depth_stride) + " bytes, " +
        std::to_string(2 * width) + " needed for Z16 at width " + std::to_string(width));
  }
  if (!(in.depth_scale > 0.0))
    throw std::invalid_argument("realsense frame: the depth scale must be positive");
  RgbdFrame frame;
  frame.intrinsics = k;
  frame.camera_to_table = camera_to_table;
  frame.color.resize(3 * width * height);
  frame.depth_mm.resize(width * height);
  const double to_mm = in.depth_scale * 1000.0;
  for (std::size_t v = 0; v < height; ++v) {
    std::memcpy(frame.color.data() + 3 * width * v, in.colour + in.colour_stride * v, 3 * width);
    const auto* row = reinterpret_cast<const std::uint16_t*>(
        reinterpret_cast<const std::uint8_t*>(in.depth) + in.depth_stride * v);
    for (std::size_t u = 0; u < width; ++u) {
      const double mm = std::round(row[u] * to_mm);
      if (mm > 65535.0) {
        throw std::invalid_argument("realsense frame: a reading of " + std::to_string(mm / 1000.0) +
                                    " m at (" + std::to_string(u) + ", " + std::to_string(v) +
                                    ") is beyond what millimetres in 16 bits hold");
      }
      frame.depth_mm[width * v + u] = static_cast<std::uint16_t>(mm);
    }
  }
  return frame;
}

}  // namespace busboy
