#include "perception/utensil_pixels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "perception/height_map.h"
#include "perception/metal_pixels.h"

namespace busboy {
namespace {

constexpr double kHalfSpan = 0.011;    // m across the axis that is looked at, either side
constexpr double kRise = 0.0025;       // m above what it lies on: the utensil (its tips are 3 mm)
constexpr int kMinPoints = 6;          // per bin, to say anything about it
constexpr double kShapeLength = 0.17;  // m: the length of the shapes in perception/utensil_shape.h
constexpr double kMidHeight = 0.005;   // m above its support: where a pixel without depth is placed

// The table point a pixel sees: by its depth, or, with none, where its ray meets the plane `z`.
std::optional<Eigen::Vector3d> pointOf(const RgbdFrame& frame, int u, int v, double z) {
  if (auto p = backProject(frame, u, v)) return p;
  const std::optional<double> depth = depthAtHeight(frame, u, v, z);
  if (!depth) return std::nullopt;
  return pointAtDepth(frame, u, v, *depth);
}

}  // namespace

VariantFit classifyFromPixels(const RgbdFrame& frame, const std::vector<std::uint8_t>& metal,
                              const UtensilPose& pose, const UtensilDimensions& dims,
                              const std::function<double(const Eigen::Vector2d&)>& surface) {
  const Eigen::Vector2d axis(std::cos(pose.theta), std::sin(pose.theta));
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  const bool plausible = pose.length >= 0.148 && pose.length <= 0.215;
  const double half = 0.5 * (plausible ? pose.length : 0.21) + 0.003;
  const bool colour = metal.size() == frame.depth_mm.size();
  // The pixels that can see the utensil: the box of its corners' images.
  double u0 = frame.intrinsics.width;
  double v0 = frame.intrinsics.height;
  double u1 = 0.0;
  double v1 = 0.0;
  for (const double a : {-half, half}) {
    for (const double b : {-kHalfSpan, kHalfSpan}) {
      const Eigen::Vector2d c = pose.centre + axis * a + normal * b;
      const auto px = projectToPixel(frame.intrinsics, frame.camera_to_table,
                                     Eigen::Vector3d(c.x(), c.y(), pose.support + 0.01));
      if (!px) continue;
      u0 = std::min(u0, px->x());
      v0 = std::min(v0, px->y());
      u1 = std::max(u1, px->x());
      v1 = std::max(v1, px->y());
    }
  }
  struct Sample {
    double s;           // m along the axis from the centre
    std::uint8_t what;  // 0 gap, 1 material, 2 hidden
  };
  std::vector<Sample> samples;
  const int ua = std::max(0, static_cast<int>(std::floor(u0)) - 2);
  const int ub = std::min(frame.intrinsics.width - 1, static_cast<int>(std::ceil(u1)) + 2);
  const int va = std::max(0, static_cast<int>(std::floor(v0)) - 2);
  const int vb = std::min(frame.intrinsics.height - 1, static_cast<int>(std::ceil(v1)) + 2);
  // Whatever its profile (arched, flat, rising at the neck), no part of it is higher than this.
  const double top = pose.support + dims.highest_point;
  for (int v = va; v <= vb; ++v) {
    for (int u = ua; u <= ub; ++u) {
      const std::size_t pixel =
          static_cast<std::size_t>(v) * static_cast<std::size_t>(frame.intrinsics.width) +
          static_cast<std::size_t>(u);
      const std::optional<Eigen::Vector3d> p = pointOf(frame, u, v, pose.support + kMidHeight);
      if (!p || (!colour && frame.depth_mm[pixel] == 0)) continue;
      const Eigen::Vector2d d = p->head<2>() - pose.centre;
      const double t = d.dot(normal);
      if (std::abs(t) > kHalfSpan) continue;
      const double floor = surface(p->head<2>());
      std::uint8_t what = 0;
      if (floor > top - kRise || p->z() > top + 0.006) {
        what = 2;  // under a dish's wall, or something over it
      } else if (colour ? metal[pixel] == kMetalPixel : p->z() > floor + kRise) {
        what = 1;
      }
      samples.push_back({d.dot(axis), what});
    }
  }
  // The length as seen, when it is plausible; else every length cutlery comes in, the best fit.
  std::vector<double> lengths;
  if (plausible) lengths.push_back(pose.length);
  for (double l = 0.15; l <= 0.2101 && !plausible; l += 0.01) lengths.push_back(l);
  if (lengths.empty()) lengths.push_back(dims.length);
  VariantFit best;
  bool any = false;
  for (const double length : lengths) {
    const double scale = kShapeLength / length;  // to the shapes' length
    std::array<int, WidthProfile::kBins> material{};
    std::array<int, WidthProfile::kBins> gap{};
    std::array<int, WidthProfile::kBins> hidden{};
    for (const Sample& sample : samples) {
      const double s = sample.s * scale;
      if (std::abs(s) >= WidthProfile::kHalfLength) continue;
      const auto i = static_cast<std::size_t>((s + WidthProfile::kHalfLength) / WidthProfile::kBin);
      (sample.what == 0 ? gap : sample.what == 1 ? material : hidden)[i] += 1;
    }
    WidthProfile profile;
    for (int b = 0; b < WidthProfile::kBins; ++b) {
      const auto i = static_cast<std::size_t>(b);
      const int seen = material[i] + gap[i];
      if (seen < kMinPoints || hidden[i] > seen) {
        profile.markHidden(b);
        continue;
      }
      profile.markBare(b);
      const double width = 2.0 * kHalfSpan * material[i] / seen;
      profile.add(WidthProfile::binCentre(b), width * WidthProfile::kBin);
    }
    const VariantFit fit = classifyVariant(profile, WidthKind::Material);
    if (!any || fit.error < best.error) best = fit;
    any = true;
  }
  return best;
}

}  // namespace busboy
