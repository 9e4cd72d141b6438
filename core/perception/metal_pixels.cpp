#include "perception/metal_pixels.h"

#include <algorithm>
#include <cmath>

namespace busboy {
namespace {

double luminance(const std::uint8_t* rgb) { return rec601Luma(rgb); }

// The pixels [u0, u1) x [v0, v1) that can see the table top or anything standing on it.
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};
PixelBox tableBox(const RgbdFrame& frame, const TableSize& table) {
  const CameraIntrinsics& k = frame.intrinsics;
  double u0 = k.width, v0 = k.height, u1 = 0.0, v1 = 0.0;
  for (const double x : {-0.5 * table.x, 0.5 * table.x}) {
    for (const double y : {-0.5 * table.y, 0.5 * table.y}) {
      for (const double z : {0.0, 0.1}) {
        const auto px = projectToPixel(k, frame.camera_to_table, Eigen::Vector3d(x, y, z));
        if (!px) return {0, 0, k.width, k.height};
        u0 = std::min(u0, px->x());
        v0 = std::min(v0, px->y());
        u1 = std::max(u1, px->x());
        v1 = std::max(v1, px->y());
      }
    }
  }
  const auto clampTo = [](double x, int hi) { return std::clamp(static_cast<int>(x), 0, hi); };
  return {clampTo(std::floor(u0), k.width), clampTo(std::floor(v0), k.height),
          clampTo(std::ceil(u1) + 1, k.width), clampTo(std::ceil(v1) + 1, k.height)};
}

// The table's luminance: the median over pixels (every 4th row and column) whose depth puts them
// on the table top.
double tableLuminance(const RgbdFrame& frame, const PixelBox& box) {
  const CameraIntrinsics& k = frame.intrinsics;
  std::vector<double> seen;
  for (int v = box.v0; v < box.v1; v += 4) {
    for (int u = box.u0; u < box.u1; u += 4) {
      const std::optional<Eigen::Vector3d> p = backProject(frame, u, v);
      if (p && std::abs(p->z()) < 0.003)
        seen.push_back(luminance(&frame.color[3 * (static_cast<std::size_t>(v) * k.width + u)]));
    }
  }
  if (seen.empty()) return 1.0;
  std::nth_element(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(seen.size() / 2),
                   seen.end());
  return seen[seen.size() / 2];
}

bool saturated(const std::uint8_t* rgb, double max_saturation) {
  const int hi = std::max({rgb[0], rgb[1], rgb[2]});
  const int lo = std::min({rgb[0], rgb[1], rgb[2]});
  return hi > 0 && (hi - lo) >= max_saturation * hi;
}

}  // namespace

std::vector<std::uint8_t> metalPixels(const RgbdFrame& frame, const TableSize& table,
                                      const MetalColourParameters& p) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  if (frame.color.size() != 3 * pixels) return {};
  const PixelBox box = tableBox(frame, table);
  const double reference = tableLuminance(frame, box);
  const double dark = p.max_luminance * reference;
  const double black = p.min_luminance * reference;
  std::vector<std::uint8_t> metal(pixels, 0);
  for (int v = box.v0; v < box.v1; ++v) {
    for (int u = box.u0; u < box.u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                            static_cast<std::size_t>(u);
      const std::uint8_t* rgb = &frame.color[3 * i];
      const double y = luminance(rgb);
      if (saturated(rgb, p.max_saturation)) {
        metal[i] = y < 0.9 ? kColouredPixel : 0;
      } else {
        metal[i] = y < dark && y > black ? kMetalPixel : 0;
      }
    }
  }
  return metal;
}

void fillMetalDepth(RgbdFrame& frame, const std::vector<std::uint8_t>& metal,
                    const MetalColourParameters& p) {
  if (metal.empty()) return;
  const CameraIntrinsics& k = frame.intrinsics;
  const auto index = [&](int u, int v) {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
           static_cast<std::size_t>(u);
  };
  std::vector<std::pair<std::size_t, std::uint16_t>>
      fills;  // applied at the end: heights come from readings only
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = index(u, v);
      if (metal[i] != kMetalPixel || frame.depth_mm[i] != 0) continue;
      std::optional<double> height;
      for (int d = 1; d <= p.fill_reach && !height; ++d) {
        for (const auto& [nu, nv] :
             {std::pair{u - d, v}, std::pair{u + d, v}, std::pair{u, v - d}, std::pair{u, v + d}}) {
          if (nu < 0 || nv < 0 || nu >= k.width || nv >= k.height ||
              metal[index(nu, nv)] != kMetalPixel)
            continue;
          if (const auto q = backProject(frame, nu, nv)) {
            height = q->z();
            break;
          }
        }
      }
      // Where the pixel's ray meets the plane at that height.
      if (const std::optional<double> z =
              depthAtHeight(frame, u, v, height.value_or(p.fill_height))) {
        fills.emplace_back(i,
                           static_cast<std::uint16_t>(std::clamp(*z * 1000.0 + 0.5, 1.0, 65535.0)));
      }
    }
  }
  for (const auto& [i, mm] : fills) frame.depth_mm[i] = mm;
}

void markMetalCells(HeightMap& map, const RgbdFrame& frame, const TableSize& table,
                    const std::vector<std::uint8_t>& metal, const MetalColourParameters& p) {
  const double x_edge = 0.5 * table.x - p.edge_margin;
  const double y_edge = 0.5 * table.y - p.edge_margin;
  if (metal.empty()) return;
  const CameraIntrinsics& k = frame.intrinsics;
  const auto at = [&](int u, int v) {
    return metal[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                 static_cast<std::size_t>(u)];
  };
  for (int v = 1; v + 1 < k.height; ++v) {
    for (int u = 1; u + 1 < k.width; ++u) {
      if (at(u, v) != kMetalPixel) continue;
      bool beside_colour = false;
      for (int dv = -1; dv <= 1 && !beside_colour; ++dv) {
        for (int du = -1; du <= 1 && !beside_colour; ++du)
          beside_colour = at(u + du, v + dv) == kColouredPixel;
      }
      if (beside_colour) continue;
      const std::optional<Eigen::Vector3d> q = backProject(frame, u, v);
      if (!q || std::abs(q->x()) > x_edge || std::abs(q->y()) > y_edge) continue;
      if (const std::optional<int> cell = map.cellIndex(q->x(), q->y())) {
        map.markMetal(*cell, static_cast<float>(std::max(q->z(), p.lift)));
      }
    }
  }
}

}  // namespace busboy
