// The outlines of the project's fork and spoon (resources/make_cell_description.py draws the
// same ones for the twin) as width along the long axis, and the test of a measured width profile
// against them. Both are 0.17 m long and at most 0.018 m wide; what tells them apart is the
// spoon's narrow waist before its bowl where the fork is at full width, and the fork's tines.
#pragma once

#include <array>

#include "model/tableware.h"

namespace busboy {

// What a width measures: the outline (gaps between tines filled, as a 2 mm height map sees it)
// or the material (the tines alone, as the camera's 1.3 mm pixels see them).
enum class WidthKind { Outline, Material };

// Width (m) of a utensil at s (m along its axis from its centre, the head towards +s).
double utensilWidthAt(UtensilVariant variant, double s, WidthKind kind = WidthKind::Outline);

// Half the length a whole utensil shows in the height map (m): all of it, its tips included.
inline constexpr double kVisibleHalfLength = 0.0845;
// Half the length its shape is compared over (m): the tips, 3 mm high, come and go with noise.
inline constexpr double kShapeHalfLength = 0.078;

// A measured width profile: area (m^2) per 4 mm of the axis, over [-0.084, 0.084] m.
class WidthProfile {
 public:
  static constexpr int kBins = 42;
  static constexpr double kBin = 0.004;
  static constexpr double kHalfLength = 0.5 * kBins * kBin;

  // Adds `area` at s (m from the centre along the axis); outside the range it is ignored.
  void add(double s, double area);
  // Mean width (m) over bin b, and whether anything of the utensil was seen there.
  double width(int b) const { return area_[static_cast<std::size_t>(b)] / kBin; }
  bool seen(int b) const { return area_[static_cast<std::size_t>(b)] > 0.0; }
  // Whether bin b was in view: the utensil was seen there, or the bare table where it would be
  // (an empty bin that something else hides says nothing about the shape).
  // A bin where something else hides part of the utensil's width is never in view.
  bool inView(int b) const {
    const auto i = static_cast<std::size_t>(b);
    return !hidden_[i] && (seen(b) || bare_[i]);
  }
  void markBare(int b) { bare_[static_cast<std::size_t>(b)] = true; }
  void markHidden(int b) { hidden_[static_cast<std::size_t>(b)] = true; }
  static double binCentre(int b) { return -kHalfLength + (b + 0.5) * kBin; }

 private:
  std::array<double, kBins> area_{};
  std::array<bool, kBins> bare_{};
  std::array<bool, kBins> hidden_{};
};

struct VariantFit {
  UtensilVariant variant = UtensilVariant::Fork;
  double confidence = 0.0;    // 0 when both shapes fit alike, towards 1 as one fits far better
  bool head_positive = true;  // the head lies towards +s
  double error = 0.0;         // m^2: the chosen shape's variance of width differences
};

// The shape (either way round) whose widths are closest to the profile's over the bins in view:
// an outline's less a common offset (the height map widens every edge by part of a cell), a
// material profile's as measured (the colour image's widths are true).
VariantFit classifyVariant(const WidthProfile& profile, WidthKind kind = WidthKind::Outline);

}  // namespace busboy
