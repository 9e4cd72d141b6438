// Real cutlery is not one shape: the twin draws each fork or spoon in one of three underside
// profiles (arched to 15 mm at the middle, lying flat at 3 mm, rising at the neck) and stretched
// along its axis to a length of 0.15 to 0.21 m, chosen per item from a seed and the item's id, so
// an item keeps its shape for a whole run (in the gripper and the bin too).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace busboy {

struct UtensilShape {
  std::string mesh;      // "fork", "fork_flat", "fork_neck", "spoon", ...:
                         // resources/meshes/tableware/<mesh>.obj
  double length = 0.17;  // m along the axis; the meshes are drawn 0.17 m long
};

inline constexpr double kUtensilMeshLength = 0.17;  // m
inline constexpr double kShortestUtensil = 0.15;    // m
inline constexpr double kLongestUtensil = 0.21;     // m

// The shape of the utensil `id` whose plain mesh is `mesh` ("fork" or "spoon"). seed 0 keeps the
// plain mesh at 0.17 m (the shape the project's rules and outcome model assume).
UtensilShape utensilShape(std::string_view mesh, std::string_view id, std::uint64_t seed);

// Every utensil mesh the shapes use, plain ones first.
const std::vector<std::string>& utensilMeshNames();

}  // namespace busboy
