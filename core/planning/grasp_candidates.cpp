#include "planning/grasp_candidates.h"

#include <algorithm>
#include <numbers>

#include "model/stack_geometry.h"

namespace busboy {

Vec2 unitCentre(const TableState& state, ItemLocation unit) { return state.item(unit).centre(); }

double unitGraspRadius(const TableState& state, ItemLocation unit, const PlanningModel& model) {
  const Item& lowest = state.item(unit);
  if (!isDish(lowest.kind)) return 0.0;
  return dishDimensions(lowest, model.cell.tableware).rim_radius;
}

double unitGraspHeight(const TableState& state, ItemLocation unit, const PlanningModel& model) {
  return graspHeight(state.stack(unit.stack), unit.level, model.cell.tableware, model.cell.gripper);
}

GraspPose singleGraspPose(const TableState& state, ItemLocation unit, double rim_angle,
                          const PlanningModel& model) {
  const Item& lowest = state.item(unit);
  const double z = unitGraspHeight(state, unit, model);
  if (!isDish(lowest.kind)) {
    // The top utensil of the unit is the one the fingers meet first; with utensils stacked on
    // one another they share the axis.
    const Item& top = state.stack(unit.stack).top();
    return GraspPose{{top.x, top.y, z}, wrapAxisAngle(top.theta + 0.5 * std::numbers::pi)};
  }
  const Vec2 p = lowest.centre() + unitGraspRadius(state, unit, model) * direction(rim_angle);
  return GraspPose{{p.x, p.y, z}, wrapAxisAngle(rim_angle)};
}

MultiGraspGeometry multiGraspGeometry(const TableState& state, ItemLocation a, ItemLocation b,
                                      const PlanningModel& model) {
  return multiGraspGeometry(unitCentre(state, a), unitGraspRadius(state, a, model),
                            unitCentre(state, b), unitGraspRadius(state, b, model));
}

MultiGraspGeometry multiGraspGeometry(Vec2 ca, double ra, Vec2 cb, double rb) {
  const double d = distance(ca, cb);
  const Vec2 u = d > 0.0 ? (1.0 / d) * (cb - ca) : Vec2{1.0, 0.0};
  MultiGraspGeometry g;
  g.point_a = ca + ra * u;
  g.point_b = cb - rb * u;
  g.lateral_distance = std::max(0.0, d - ra - rb);
  return g;
}

GraspPose multiGraspPose(const TableState& state, ItemLocation a, ItemLocation b,
                         const PlanningModel& model) {
  const MultiGraspGeometry g = multiGraspGeometry(state, a, b, model);
  const Vec2 mid = 0.5 * (g.point_a + g.point_b);
  const Vec2 line = unitCentre(state, b) - unitCentre(state, a);
  const double z = std::min(unitGraspHeight(state, a, model), unitGraspHeight(state, b, model));
  return GraspPose{{mid.x, mid.y, z}, wrapAxisAngle(std::atan2(line.y, line.x))};
}

Grasp makeSingleGrasp(const TableState& state, ItemLocation unit, double rim_angle,
                      const PlanningModel& model) {
  return Grasp{{state.item(unit).id}, singleGraspPose(state, unit, rim_angle, model)};
}

Grasp makeMultiGrasp(const TableState& state, ItemLocation a, ItemLocation b,
                     const PlanningModel& model) {
  return Grasp{{state.item(a).id, state.item(b).id}, multiGraspPose(state, a, b, model)};
}

}  // namespace busboy
