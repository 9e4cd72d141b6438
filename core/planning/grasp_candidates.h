// Grasp candidates as the paper builds them (Section II-C): for cups and bowls a point on the
// rim with the jaws closing across the rim (perpendicular to its tangent); for utensils the
// highest point along the long axis with the jaws closing across the axis. In this model a
// utensil's highest point is at the middle of its axis, where the caging pull also holds it.
//
// A grasp unit is an ItemLocation: the item there and everything above it are lifted.
#pragma once

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/planning_model.h"

namespace busboy {

// Where the unit is grasped from: its lowest item's centre, and the rim radius when that item
// is a dish (0 for a utensil, whose grasp point is its centre).
Vec2 unitCentre(const TableState& state, ItemLocation unit);
double unitGraspRadius(const TableState& state, ItemLocation unit, const PlanningModel& model);
double unitGraspHeight(const TableState& state, ItemLocation unit, const PlanningModel& model);

// A single-object grasp; rim_angle (radians) picks the point on a dish's rim.
GraspPose singleGraspPose(const TableState& state, ItemLocation unit, double rim_angle,
                          const PlanningModel& model);
// The two facing grasp points of a multi-object grasp, and their lateral distance.
struct MultiGraspGeometry {
  Vec2 point_a;
  Vec2 point_b;
  double lateral_distance = 0.0;
};
MultiGraspGeometry multiGraspGeometry(const TableState& state, ItemLocation a, ItemLocation b,
                                      const PlanningModel& model);
// The same from the two units' centres and grasp radii (unitCentre, unitGraspRadius; metres,
// table frame), for units that stand in different states.
MultiGraspGeometry multiGraspGeometry(Vec2 ca, double ra, Vec2 cb, double rb);
// Centred between the facing grasp points, jaws closing along the line joining them, at the
// lower of the two grasp heights.
GraspPose multiGraspPose(const TableState& state, ItemLocation a, ItemLocation b,
                         const PlanningModel& model);

Grasp makeSingleGrasp(const TableState& state, ItemLocation unit, double rim_angle,
                      const PlanningModel& model);
Grasp makeMultiGrasp(const TableState& state, ItemLocation a, ItemLocation b,
                     const PlanningModel& model);

}  // namespace busboy
