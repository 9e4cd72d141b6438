#include "planning/planning_model.h"

namespace busboy {

RuleParameters RuleParameters::fromCell(const CellParameters& cell) {
  RuleParameters rules;
  rules.grasp_opening = cell.gripper.max_opening;
  rules.jaw_height = cell.gripper.jaw_height;
  return rules;
}

PlanningModel makePlanningModel(const CellParameters& cell) {
  return PlanningModel{cell, RuleParameters::fromCell(cell)};
}

const PlanningModel& defaultPlanningModel() {
  static const PlanningModel model = makePlanningModel();
  return model;
}

}  // namespace busboy
