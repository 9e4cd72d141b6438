#include "planning/rules.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

#include "common/format.h"
#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

// The box around a region's footprints, grown by their radii.
struct Box {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  double distance(Vec2 p) const {
    const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
    const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
    return norm({dx, dy});
  }
};

Box boxAround(const std::vector<Footprint>& region) {
  Box box;
  for (const Footprint& f : region) {
    for (const Vec2& p : f.hull) {
      box.lo = {std::min(box.lo.x, p.x - f.radius), std::min(box.lo.y, p.y - f.radius)};
      box.hi = {std::max(box.hi.x, p.x + f.radius), std::max(box.hi.y, p.y + f.radius)};
    }
  }
  return box;
}

// The gap between everything of the table except the stacks in `skip` and `region`, and in
// `nearest_id` the item nearest to it.
double clearance(const TableState& state, const std::vector<Footprint>& region,
                 std::initializer_list<std::size_t> skip, const TablewareDimensions& dims,
                 std::string* nearest_id) {
  double best = std::numeric_limits<double>::infinity();
  // An item lies within its bounding circle, so one whose circle is clear of the region's box
  // by at least the best gap so far cannot be nearer (nor equal and named instead): it is
  // skipped before its footprint is made, which on a full table is most of them. (Only clear:
  // the gap of overlapping footprints is their depth, which no such circle bounds.)
  const Box box = boxAround(region);
  const double utensil_reach = norm({0.5 * dims.utensil.length, 0.5 * dims.utensil.width});
  for (std::size_t k = 0; k < state.stacks().size(); ++k) {
    if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
    const Stack& s = state.stack(k);
    for (const Item& it : s.items) {
      const double reach = isDish(it.kind) ? dishDimensions(it, dims).rim_radius : utensil_reach;
      const double apart = box.distance(it.centre()) - reach;
      if (apart > 0.0 && apart >= best) continue;
      const Footprint f = itemFootprint(it, dims);
      for (const Footprint& r : region) {
        const double g = gap(f, r);
        if (g < best) {
          best = g;
          if (nearest_id) *nearest_id = it.id;
        }
      }
    }
  }
  return best;
}

// Travel of stack A along `path` until it first comes within `stop_gap` of stack B, as a
// fraction of the path: the least at which some footprint of A reaches one of B's (each pair
// in closed form, contactAlong), 1 when none does on the way, 0 when one already is.
double travelUntilGap(const Stack& a, const Stack& b, Vec2 path, double stop_gap,
                      const TablewareDimensions& dims) {
  const auto prints_a = stackFootprints(a, dims);
  const auto prints_b = stackFootprints(b, dims);
  double first = 1.0;
  for (const Footprint& fa : prints_a)
    for (const Footprint& fb : prints_b)
      first = std::min(first, contactAlong(fa, fb, path, stop_gap));
  return first;
}

}  // namespace

Result<void> checkGraspUnit(const TableState& state, ItemLocation unit,
                            const PlanningModel& model) {
  const Stack& s = state.stack(unit.stack);
  const double spread = lipSpread(s, unit.level, model.cell.tableware);
  if (spread > model.rules.jaw_height + 1e-12) {
    return Result<void>::refused(
        "\"" + state.item(unit).id + "\" and what is above it have a lip spread of " +
        formatMetres(spread) + ", beyond the jaw height " + formatMetres(model.rules.jaw_height));
  }
  return Result<void>::success();
}

Result<void> checkMultiGrasp(const TableState& state, ItemLocation a, ItemLocation b,
                             const PlanningModel& model) {
  const std::string ida = state.item(a).id;
  const std::string idb = state.item(b).id;
  if (a.stack == b.stack)
    return Result<void>::refused("\"" + ida + "\" and \"" + idb + "\" are in one stack");
  if (Result<void> v = checkGraspUnit(state, a, model); !v) return v;
  if (Result<void> v = checkGraspUnit(state, b, model); !v) return v;
  const double dz = std::abs(unitGraspHeight(state, a, model) - unitGraspHeight(state, b, model));
  if (dz > model.rules.multi_grasp_height_threshold + 1e-12) {
    return Result<void>::refused("grasp heights of \"" + ida + "\" and \"" + idb + "\" differ by " +
                                 formatMetres(dz) + ", more than " +
                                 formatMetres(model.rules.multi_grasp_height_threshold));
  }
  const double lateral = multiGraspGeometry(state, a, b, model).lateral_distance;
  if (!(lateral < model.rules.grasp_opening)) {
    return Result<void>::refused("grasp points of \"" + ida + "\" and \"" + idb + "\" are " +
                                 formatMetres(lateral) + " apart, not below the opening " +
                                 formatMetres(model.rules.grasp_opening));
  }
  return Result<void>::success();
}

Result<Pull> planPull(const TableState& state, std::size_t moved_stack, std::size_t toward_stack,
                      const PlanningModel& model) {
  using Planned = Result<Pull>;
  const TablewareDimensions& dims = model.cell.tableware;
  const RuleParameters& rules = model.rules;
  if (moved_stack == toward_stack) return Planned::refused("a stack cannot be pulled to itself");
  const Stack& a = state.stack(moved_stack);
  const Stack& b = state.stack(toward_stack);
  const ItemLocation ua{moved_stack, 0};
  const ItemLocation ub{toward_stack, 0};
  const std::string ida = a.bottom().id;
  const std::string idb = b.bottom().id;
  for (const ItemLocation u : {ua, ub}) {
    if (Result<void> v = checkGraspUnit(state, u, model); !v) return Planned::refused(v.reason);
  }
  const double dz = std::abs(unitGraspHeight(state, ua, model) - unitGraspHeight(state, ub, model));
  if (dz > rules.multi_grasp_height_threshold + 1e-12) {
    return Planned::refused("no multi-object grasp can follow: grasp heights of \"" + ida +
                            "\" and \"" + idb + "\" differ by " + formatMetres(dz));
  }
  const bool dishes = isDish(a.bottom().kind) && isDish(b.bottom().kind);
  const bool utensils = !isDish(a.bottom().kind) && !isDish(b.bottom().kind);
  if (!dishes && !utensils) {
    return Planned::refused("a dish and a utensil cannot be grasped together");
  }
  const Vec2 ca = a.bottom().centre();
  const Vec2 cb = b.bottom().centre();
  Vec2 target;
  if (dishes) {
    const double d = distance(ca, cb);
    const Vec2 u = (1.0 / d) * (cb - ca);
    target = cb - (stackOuterRadius(a, dims) + stackOuterRadius(b, dims) + rules.pull_end_gap) * u;
  } else {
    // Caging pull: the utensil keeps its axis and ends alongside the other, on its own side.
    const Vec2 n = perpendicular(direction(b.bottom().theta));
    const double side = dot(ca - cb, n) >= 0.0 ? 1.0 : -1.0;
    target = cb + (side * (dims.utensil.width + rules.pull_end_gap)) * n;
  }
  const Vec2 path = target - ca;
  const double lambda = travelUntilGap(a, b, path, rules.pull_end_gap - 1e-9, dims);
  const Vec2 displacement = lambda * path;
  if (norm(displacement) < 1e-4) {
    return Planned::refused("\"" + ida + "\" is already against \"" + idb + "\"");
  }
  std::vector<Footprint> corridor;
  std::vector<Footprint> end_prints;
  for (const Item& it : a.items) {
    const Footprint f = itemFootprint(it, dims);
    corridor.push_back(sweep(f, displacement));
    Item moved = it;
    moved.x += displacement.x;
    moved.y += displacement.y;
    end_prints.push_back(itemFootprint(moved, dims));
  }
  for (const Footprint& f : end_prints) {
    if (tableMargin(f, state.table()) < 0.0) {
      return Planned::refused("\"" + ida + "\" would end off the table");
    }
  }
  std::string blocker;
  const double free = clearance(state, corridor, {moved_stack, toward_stack}, dims, &blocker);
  if (!(free > rules.corridor_clearance)) {
    return Planned::refused("\"" + blocker + "\" lies in the corridor from \"" + ida + "\" to \"" +
                            idb + "\" (" + formatMetres(std::max(free, 0.0)) + " from it)");
  }
  // The moved stack's unit after the pull, without a copy of the table to move it on.
  const double lateral =
      multiGraspGeometry(unitCentre(state, ua) + displacement, unitGraspRadius(state, ua, model),
                         unitCentre(state, ub), unitGraspRadius(state, ub, model))
          .lateral_distance;
  if (!(lateral < rules.grasp_opening)) {
    return Planned::refused("after the pull \"" + ida + "\" and \"" + idb + "\" would still be " +
                            formatMetres(lateral) + " apart" +
                            (lambda < 1.0 ? ", as the drag meets \"" + idb + "\" on the way" : ""));
  }
  Pull pull;
  pull.moved = ida;
  pull.toward = idb;
  pull.displacement = displacement;
  const Vec2 heading = (1.0 / norm(displacement)) * displacement;
  if (dishes) {
    // Internal pull: the closed gripper stands inside the dish near the floor and drags it by
    // the inner wall on the side it moves to.
    const DishDimensions& dish = dishDimensions(a.bottom(), dims);
    const Vec2 start = ca + (0.5 * dish.base_radius) * heading;
    const double z = dims.floor_thickness + 0.01;
    pull.start = {start.x, start.y, z};
    pull.end = {start.x + displacement.x, start.y + displacement.y, z};
    pull.theta_start = pull.theta_end =
        wrapAxisAngle(std::atan2(heading.y, heading.x) + 0.5 * std::numbers::pi);
  } else {
    // Caging pull: the open jaws straddle the utensil's middle, across its axis.
    const double z = unitGraspHeight(state, ua, model);
    pull.start = {ca.x, ca.y, z};
    pull.end = {ca.x + displacement.x, ca.y + displacement.y, z};
    pull.theta_start = pull.theta_end = wrapAxisAngle(a.bottom().theta + 0.5 * std::numbers::pi);
  }
  return Planned::success(std::move(pull));
}

Result<StackMove> planStack(const TableState& state, ItemLocation moved, std::size_t onto_stack,
                            double rim_angle, const PlanningModel& model) {
  using Planned = Result<StackMove>;
  const TablewareDimensions& dims = model.cell.tableware;
  if (moved.stack == onto_stack)
    return Planned::refused("an item cannot be stacked onto its own stack");
  if (Result<void> v = checkGraspUnit(state, moved, model); !v) return Planned::refused(v.reason);
  const Item& lowest = state.item(moved);
  const Item& target = state.stack(onto_stack).top();
  const double ra = stackingRadius(lowest, dims);
  const double rb = stackingRadius(target, dims);
  if (ra > rb) {
    return Planned::refused("a " + std::string(toString(lowest.kind)) + " (radius " +
                            formatMetres(ra) + ") cannot go onto a " +
                            std::string(toString(target.kind)) + " (radius " + formatMetres(rb) +
                            ")");
  }
  const Stack merged = stackedResult(state, moved, onto_stack);
  const std::size_t moved_level = state.stack(onto_stack).size();
  const double spread = lipSpread(merged, 0, dims);
  if (spread > model.rules.jaw_height + 1e-12) {
    return Planned::refused("stacking \"" + lowest.id + "\" onto \"" + target.id +
                            "\" gives a lip spread of " + formatMetres(spread) +
                            ", beyond the jaw height " + formatMetres(model.rules.jaw_height));
  }
  std::vector<Footprint> prints;
  for (std::size_t level = moved_level; level < merged.items.size(); ++level) {
    prints.push_back(itemFootprint(merged.items[level], dims));
  }
  for (const Footprint& f : prints) {
    if (tableMargin(f, state.table()) < 0.0) {
      return Planned::refused("\"" + lowest.id + "\" would stick out over the table's edge");
    }
  }
  // The moved part leaves its old place; what stays below it still counts as an obstacle. A
  // whole stack that moves is skipped where it stands, not taken off a copy of the table (the
  // others keep their order, so the same blocker is named).
  std::string blocker;
  double free = 0.0;
  if (moved.level == 0) {
    free = clearance(state, prints, {onto_stack, moved.stack}, dims, &blocker);
  } else {
    TableState without = state;
    without.takeFrom(moved);
    const auto onto_after = without.locate(target.id);
    free = clearance(without, prints, {onto_after->stack}, dims, &blocker);
  }
  if (free < -1e-9) {
    return Planned::refused("\"" + lowest.id + "\" on \"" + target.id + "\" would overlap \"" +
                            blocker + "\"");
  }
  StackMove move;
  move.moved = lowest.id;
  move.onto = target.id;
  move.pick = singleGraspPose(state, moved, rim_angle, model);
  const Vec2 delta = merged.items[moved_level].centre() - lowest.centre();
  const double place_z = graspHeight(merged, moved_level, dims, model.cell.gripper);
  move.place = {move.pick.point.x + delta.x, move.pick.point.y + delta.y, place_z};
  move.theta_place = move.pick.theta;
  if (lowest.kind == Kind::Utensil && target.kind == Kind::Utensil) {
    const Vec2 c = merged.items[moved_level].centre();
    move.place = {c.x, c.y, place_z};
    move.theta_place = wrapAxisAngle(target.theta + 0.5 * std::numbers::pi);
  }
  return Planned::success(std::move(move));
}

}  // namespace busboy
