#include "frame_image.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace busboy {

QImage colourImage(const RgbdFrame& frame) {
  const int w = frame.intrinsics.width;
  const int h = frame.intrinsics.height;
  if (frame.color.size() != static_cast<std::size_t>(w) * h * 3) return {};
  QImage image(w, h, QImage::Format_RGB888);
  for (int row = 0; row < h; ++row) {
    std::memcpy(image.scanLine(row), frame.color.data() + static_cast<std::size_t>(row) * w * 3,
                static_cast<std::size_t>(w) * 3);
  }
  return image;
}

QImage depthImage(const RgbdFrame& frame, int near_mm, int far_mm) {
  const int w = frame.intrinsics.width;
  const int h = frame.intrinsics.height;
  if (frame.depth_mm.size() != static_cast<std::size_t>(w) * h || far_mm <= near_mm) return {};
  // Hue from red (near) through yellow and green to blue (far), looked up in 256 steps.
  std::array<QColor, 256> map;
  for (std::size_t i = 0; i < map.size(); ++i)
    map[i] = QColor::fromHsvF(0.66 * static_cast<double>(i) / 255.0, 0.9, 1.0);
  QImage image(w, h, QImage::Format_RGB888);
  for (int row = 0; row < h; ++row) {
    std::uint8_t* out = image.scanLine(row);
    for (int col = 0; col < w; ++col) {
      const std::uint16_t d = frame.depth_mm[static_cast<std::size_t>(row) * w + col];
      std::uint8_t* px = out + 3 * col;
      if (d == 0) {
        px[0] = px[1] = px[2] = 0;
        continue;
      }
      const double t =
          std::clamp((static_cast<double>(d) - near_mm) / (far_mm - near_mm), 0.0, 1.0);
      const QColor& c = map[static_cast<std::size_t>(t * 255.0)];
      px[0] = static_cast<std::uint8_t>(c.red());
      px[1] = static_cast<std::uint8_t>(c.green());
      px[2] = static_cast<std::uint8_t>(c.blue());
    }
  }
  return image;
}

}  // namespace busboy
