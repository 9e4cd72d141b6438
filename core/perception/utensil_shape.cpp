#include "perception/utensil_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace busboy {
namespace {

double lerp(double s, double s0, double s1, double w0, double w1) {
  return w0 + (w1 - w0) * (s - s0) / (s1 - s0);
}

}  // namespace

double utensilWidthAt(UtensilVariant variant, double s, WidthKind kind) {
  if (s < -0.085 || s > 0.085) return 0.0;
  if (variant == UtensilVariant::Spoon) {
    const double e = (s - 0.06) / 0.025;
    const double bowl = e * e < 1.0 ? 0.018 * std::sqrt(1.0 - e * e) : 0.0;
    if (s <= 0.02) return std::max(bowl, lerp(s, -0.085, 0.02, 0.009, 0.010));
    if (s <= 0.035) return std::max(bowl, lerp(s, 0.02, 0.035, 0.010, 0.014));
    return bowl;
  }
  if (s <= 0.01) return lerp(s, -0.085, 0.01, 0.010, 0.012);
  if (s <= 0.03) return lerp(s, 0.01, 0.03, 0.012, 0.018);
  if (s <= 0.045) return 0.018;
  // Four tines 4.5 mm apart, 3 mm wide at the neck and 2.5 mm at the tips: the gaps are
  // narrower than a height-map cell, which sees their outline.
  return kind == WidthKind::Outline ? 0.0165 : lerp(s, 0.045, 0.085, 0.012, 0.010);
}

void WidthProfile::add(double s, double area) {
  const double b = std::floor((s + kHalfLength) / kBin);
  if (b < 0.0 || b >= kBins) return;
  area_[static_cast<std::size_t>(b)] += area;
}

VariantFit classifyVariant(const WidthProfile& profile, WidthKind kind) {
  double errors[2][2];  // [variant][head towards +s]
  for (int v = 0; v < 2; ++v) {
    for (int dir = 0; dir < 2; ++dir) {
      const UtensilVariant variant = v == 0 ? UtensilVariant::Fork : UtensilVariant::Spoon;
      double sum_d = 0.0;
      double sum_d2 = 0.0;
      int n = 0;
      for (int b = 0; b < WidthProfile::kBins; ++b) {
        const double s = WidthProfile::binCentre(b);
        if (std::abs(s) > kShapeHalfLength || !profile.inView(b)) continue;
        const double d = profile.width(b) - utensilWidthAt(variant, dir == 1 ? s : -s, kind);
        sum_d += d;
        sum_d2 += d * d;
        ++n;
      }
      // Variance about the mean difference: the fit with the best common offset.
      // The outline (height map) is compared less a common offset; the material (the colour's
      // metal pixels) as measured, since its widths are true to the millimetre and a spoon's
      // waist is what is narrower.
      errors[v][dir] = n == 0                        ? std::numeric_limits<double>::infinity()
                       : kind == WidthKind::Material ? sum_d2 / n
                                                     : sum_d2 / n - (sum_d / n) * (sum_d / n);
    }
  }
  const double fork = std::min(errors[0][0], errors[0][1]);
  const double spoon = std::min(errors[1][0], errors[1][1]);
  VariantFit fit;
  fit.variant = fork <= spoon ? UtensilVariant::Fork : UtensilVariant::Spoon;
  const int v = fork <= spoon ? 0 : 1;
  fit.head_positive = errors[v][1] <= errors[v][0];
  const double best = std::min(fork, spoon);
  const double other = std::max(fork, spoon);
  fit.error = best;
  fit.confidence = std::isfinite(other) && other > 0.0 ? (other - best) / other : 0.0;
  return fit;
}

}  // namespace busboy
