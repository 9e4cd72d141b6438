#include "model/stack_geometry.h"

#include <algorithm>

#include "common/check.h"

namespace busboy {
namespace {

double riseOn(const Item& below, const Item& above, const TablewareDimensions& dims) {
  if (below.kind == Kind::Utensil) return dims.utensil.thickness;
  if (above.kind == below.kind) return dims.same_kind_nesting_rise;
  return dims.floor_thickness;  // a cup in a bowl, a utensil in a dish
}

double lipAbove(const Item& item, double base_z, const TablewareDimensions& dims) {
  if (item.kind == Kind::Utensil) return base_z + dims.utensil.highest_point;
  return base_z + dishDimensions(item.kind, dims).height;
}

}  // namespace

std::vector<double> baseHeights(const Stack& stack, const TablewareDimensions& dims) {
  std::vector<double> z(stack.items.size(), 0.0);
  for (std::size_t i = 1; i < stack.items.size(); ++i) {
    z[i] = z[i - 1] + riseOn(stack.items[i - 1], stack.items[i], dims);
  }
  return z;
}

std::vector<double> lipHeights(const Stack& stack, const TablewareDimensions& dims) {
  std::vector<double> z = baseHeights(stack, dims);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = lipAbove(stack.items[i], z[i], dims);
  return z;
}

double stackTopHeight(const Stack& stack, const TablewareDimensions& dims) {
  const std::vector<double> lips = lipHeights(stack, dims);
  return lips.empty() ? 0.0 : *std::max_element(lips.begin(), lips.end());
}

double lipSpread(const Stack& stack, std::size_t from_level, const TablewareDimensions& dims) {
  BUSBOY_CHECK(from_level < stack.items.size(), "lipSpread: level beyond the top of the stack");
  const std::vector<double> lips = lipHeights(stack, dims);
  bool any_dish = false;
  for (std::size_t i = from_level; i < lips.size(); ++i) any_dish |= isDish(stack.items[i].kind);
  double lo = 1e9;
  double hi = -1e9;
  for (std::size_t i = from_level; i < lips.size(); ++i) {
    if (any_dish && !isDish(stack.items[i].kind)) continue;
    lo = std::min(lo, lips[i]);
    hi = std::max(hi, lips[i]);
  }
  return hi - lo;
}

std::size_t lowestGraspableLevel(const Stack& stack, const TablewareDimensions& dims,
                                 const GripperDimensions& gripper) {
  for (std::size_t k = 0; k < stack.items.size(); ++k) {
    if (lipSpread(stack, k, dims) <= gripper.jaw_height + 1e-12) return k;
  }
  return stack.items.size() - 1;
}

double graspHeight(const Stack& stack, std::size_t from_level, const TablewareDimensions& dims,
                   const GripperDimensions& gripper) {
  BUSBOY_CHECK(from_level < stack.items.size(), "graspHeight: level beyond the top of the stack");
  const std::vector<double> lips = lipHeights(stack, dims);
  double highest_dish_lip = -1.0;
  for (std::size_t i = from_level; i < lips.size(); ++i) {
    if (isDish(stack.items[i].kind)) highest_dish_lip = std::max(highest_dish_lip, lips[i]);
  }
  const double z = highest_dish_lip >= 0.0 ? highest_dish_lip - gripper.rim_grasp_depth : lips.back();
  return std::max(z, 0.005);
}

double stackOuterRadius(const Stack& stack, const TablewareDimensions& dims) {
  const Item& bottom = stack.bottom();
  if (isDish(bottom.kind)) return dishDimensions(bottom.kind, dims).rim_radius;
  return 0.5 * dims.utensil.width;
}

}  // namespace busboy
