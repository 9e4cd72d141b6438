// The fixed description the planner works with: the cell and the thresholds of the paper's
// allowability rules (Section IV-B), each a named parameter. Immutable; share by reference.
#pragma once

#include "common/result.h"

#include <optional>
#include <string>
#include <utility>

#include "model/cell_parameters.h"

namespace busboy {

struct RuleParameters {
  // Multi-object grasp: the two grasp heights may differ by at most this much (metres).
  double multi_grasp_height_threshold = 0.02;
  // Multi-object grasp: the lateral distance between the two grasp points must be below this;
  // the paper's w, the gripper's maximum opening.
  double grasp_opening = 0.085;
  // Stack: the resulting stack's lip spread must stay within this; the paper's h.
  double jaw_height = 0.045;
  // Pull: the dragged stack stops this far from the stack it is pulled to (metres).
  double pull_end_gap = 0.005;
  // Pull: every other item must stay more than this far from the swept corridor (metres); an
  // item within it, or touching the corridor, blocks the pull.
  double corridor_clearance = 0.005;

  static RuleParameters fromCell(const CellParameters& cell);
};

struct PlanningModel {
  CellParameters cell;
  RuleParameters rules;
};

PlanningModel makePlanningModel(const CellParameters& cell = defaultCell());
const PlanningModel& defaultPlanningModel();

}  // namespace busboy
