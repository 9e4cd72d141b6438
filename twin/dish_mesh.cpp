#include "dish_mesh.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace busboy {

std::string dishObj(const DishDimensions& d, double floor_thickness, int segments) {
  const std::array<std::array<double, 2>, 6> profile{{{0.0, 0.0},
                                                      {d.base_radius, 0.0},
                                                      {d.rim_radius, d.height},
                                                      {d.rim_radius - d.wall, d.height},
                                                      {d.base_radius - d.wall, floor_thickness},
                                                      {0.0, floor_thickness}}};
  std::string text = "# " + d.name + ": rim radius " + std::to_string(d.rim_radius) + ", foot " +
                     std::to_string(d.base_radius) + ", height " + std::to_string(d.height) + "\n";
  char line[96];
  // One ring of vertex numbers (1-based) per profile point; a point on the axis is one vertex.
  std::vector<std::vector<int>> rings;
  int next = 1;
  for (const auto& [r, z] : profile) {
    std::vector<int> ring;
    if (r == 0.0) {
      std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", 0.0, 0.0, z);
      text += line;
      ring.assign(static_cast<std::size_t>(segments), next++);
    } else {
      for (int k = 0; k < segments; ++k) {
        const double t = 2.0 * std::numbers::pi * k / segments;
        std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", r * std::cos(t), r * std::sin(t), z);
        text += line;
        ring.push_back(next++);
      }
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const std::vector<int>& a = rings[i];
    const std::vector<int>& b = rings[i + 1];
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::size_t k2 = (k + 1) % a.size();
      if (a[k] != a[k2]) {
        std::snprintf(line, sizeof line, "f %d %d %d\n", a[k], a[k2], b[k2]);
        text += line;
      }
      if (b[k] != b[k2]) {
        std::snprintf(line, sizeof line, "f %d %d %d\n", a[k], b[k2], b[k]);
        text += line;
      }
    }
  }
  return text;
}

}  // namespace busboy
