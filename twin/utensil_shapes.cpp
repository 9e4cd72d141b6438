#include "utensil_shapes.h"

#include <array>

#include "common/rng.h"

namespace busboy {

UtensilShape utensilShape(std::string_view mesh, std::string_view id, std::uint64_t seed) {
  if (seed == 0) return {std::string(mesh), kUtensilMeshLength};
  static constexpr std::array<std::string_view, 3> kProfiles{"", "_flat", "_neck"};
  Rng rng(mixSeed(mixSeed(seed, "utensil shape"), id));
  UtensilShape shape;
  shape.mesh = std::string(mesh) + std::string(kProfiles[rng.below(kProfiles.size())]);
  shape.length = rng.uniform(kShortestUtensil, kLongestUtensil);
  return shape;
}

const std::vector<std::string>& utensilMeshNames() {
  static const std::vector<std::string> names{"fork",       "spoon",     "fork_flat",
                                              "spoon_flat", "fork_neck", "spoon_neck"};
  return names;
}

}  // namespace busboy
