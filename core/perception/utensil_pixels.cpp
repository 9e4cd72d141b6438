#include "perception/utensil_pixels.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "perception/height_map.h"

namespace busboy {
namespace {

constexpr double kHalfSpan = 0.011;    // m across the axis that is looked at, either side
constexpr double kRise = 0.0025;       // m above what it lies on: the utensil (its tips are 3 mm)
constexpr int kMinPoints = 6;          // per bin, to say anything about it

}  // namespace

VariantFit classifyFromPixels(const RgbdFrame& frame, const UtensilPose& pose, const UtensilDimensions& dims,
                              const std::function<double(const Eigen::Vector2d&)>& surface) {
  const Eigen::Vector2d axis(std::cos(pose.theta), std::sin(pose.theta));
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  const double half = 0.5 * dims.length + 0.003;
  // The pixels that can see the utensil: the box of its corners' images.
  double u0 = frame.intrinsics.width;
  double v0 = frame.intrinsics.height;
  double u1 = 0.0;
  double v1 = 0.0;
  for (const double a : {-half, half}) {
    for (const double b : {-kHalfSpan, kHalfSpan}) {
      const Eigen::Vector2d c = pose.centre + axis * a + normal * b;
      const auto px = projectToPixel(frame.intrinsics, frame.camera_to_table, Eigen::Vector3d(c.x(), c.y(), pose.support + 0.01));
      if (!px) continue;
      u0 = std::min(u0, px->x());
      v0 = std::min(v0, px->y());
      u1 = std::max(u1, px->x());
      v1 = std::max(v1, px->y());
    }
  }
  std::array<int, WidthProfile::kBins> material{};
  std::array<int, WidthProfile::kBins> gap{};
  std::array<int, WidthProfile::kBins> hidden{};
  const int ua = std::max(0, static_cast<int>(std::floor(u0)) - 2);
  const int ub = std::min(frame.intrinsics.width - 1, static_cast<int>(std::ceil(u1)) + 2);
  const int va = std::max(0, static_cast<int>(std::floor(v0)) - 2);
  const int vb = std::min(frame.intrinsics.height - 1, static_cast<int>(std::ceil(v1)) + 2);
  const double rise = dims.highest_point - dims.thickness;  // of the arch, its underside
  for (int v = va; v <= vb; ++v) {
    for (int u = ua; u <= ub; ++u) {
      const std::optional<Eigen::Vector3d> p = backProject(frame, u, v);
      if (!p) continue;
      const Eigen::Vector2d d = p->head<2>() - pose.centre;
      const double s = d.dot(axis);
      const double t = d.dot(normal);
      if (std::abs(t) > kHalfSpan || std::abs(s) >= WidthProfile::kHalfLength) continue;
      const int b = static_cast<int>((s + WidthProfile::kHalfLength) / WidthProfile::kBin);
      // The utensil's top at s, lying on its ends and arching to its highest point mid-way.
      const double top = pose.support + dims.thickness + rise * std::max(0.0, 1.0 - (s / (0.5 * dims.length)) * (s / (0.5 * dims.length)));
      const double floor = surface(p->head<2>());
      const auto i = static_cast<std::size_t>(b);
      if (floor > top - kRise || p->z() > top + 0.006) {
        ++hidden[i];  // under a dish's wall, or something over it
      } else if (p->z() > floor + kRise) {
        ++material[i];
      } else {
        ++gap[i];
      }
    }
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
  return classifyVariant(profile, WidthKind::Material);
}

}  // namespace busboy
