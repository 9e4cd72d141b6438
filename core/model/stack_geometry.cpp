#include "model/stack_geometry.h"

#include <algorithm>

#include "common/check.h"

namespace busboy {
namespace {

double lipAbove(const Item& item, double base_z, const TablewareDimensions& dims) {
  if (item.kind == Kind::Utensil) return base_z + dims.utensil.highest_point;
  return base_z + dishDimensions(item, dims).height;
}

}  // namespace

double shapeNestingRise(const DishDimensions& above, const DishDimensions& below,
                        double floor_thickness) {
  // Both walls are straight cones, so `above` fits where its foot, and its lip or the point where
  // it passes the lip of `below`, are within the inner wall of `below`; each gives a least rise.
  const double inner_foot = below.base_radius - below.wall;
  const double inner_lip = below.rim_radius - below.wall;
  const double flare_below =
      (inner_lip - inner_foot) / (below.height - floor_thickness);  // m of radius per m up
  const double flare_above = (above.rim_radius - above.base_radius) / above.height;
  const auto innerRadiusAt = [&](double z) {
    return inner_foot + flare_below * (z - floor_thickness);
  };
  double z = floor_thickness;
  if (above.base_radius > inner_foot) {
    if (flare_below <= 0.0) return below.height;
    z = floor_thickness + (above.base_radius - inner_foot) / flare_below;
  }
  if (z >= below.height) return below.height;
  if (z + above.height <= below.height) {
    if (above.rim_radius <= innerRadiusAt(z + above.height)) return z;  // wholly inside it
    if (flare_below > 0.0) {
      const double rim_z =
          floor_thickness + (above.rim_radius - inner_foot) / flare_below - above.height;
      if (rim_z + above.height <= below.height) return std::max(z, rim_z);
    }
  }
  // Its wall passes the lip of `below`: it stops where it is as wide there as the lip's inside.
  if (flare_above > 0.0) {
    z = std::max(z, below.height - (inner_lip - above.base_radius) / flare_above);
  } else if (above.base_radius > inner_lip) {
    return below.height;
  }
  return std::min(z, below.height);
}

double nestingRise(const Item& below, const Item& above, const TablewareDimensions& dims) {
  if (below.kind == Kind::Utensil) return dims.utensil.thickness;
  if (above.kind == Kind::Utensil) return dims.floor_thickness;
  const DishDimensions& a = dishDimensions(above, dims);
  const DishDimensions& b = dishDimensions(below, dims);
  for (const NestingRise& n : dims.nesting) {
    if (n.above == a.name && n.below == b.name) return n.rise;
  }
  if (dishModel(above) == dishModel(below)) return dims.same_kind_nesting_rise;
  return shapeNestingRise(a, b, dims.floor_thickness);
}

std::vector<double> baseHeights(const Stack& stack, const TablewareDimensions& dims) {
  std::vector<double> z(stack.items.size(), 0.0);
  for (std::size_t i = 1; i < stack.items.size(); ++i) {
    z[i] = z[i - 1] + nestingRise(stack.items[i - 1], stack.items[i], dims);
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
  const double z =
      highest_dish_lip >= 0.0 ? highest_dish_lip - gripper.rim_grasp_depth : lips.back();
  return std::max(z, 0.005);
}

double stackOuterRadius(const Stack& stack, const TablewareDimensions& dims) {
  const Item& bottom = stack.bottom();
  if (isDish(bottom.kind)) return dishDimensions(bottom, dims).rim_radius;
  return 0.5 * dims.utensil.width;
}

}  // namespace busboy
