// The outcome each primitive is planned for. The outcome simulator with noise off produces
// exactly this; with noise on it perturbs it. Throws std::invalid_argument when the action
// names an item that is not on the table.
#pragma once

#include <vector>

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/planning_model.h"

namespace busboy {

// The stack that results from putting `moved` (and what is above it) on top of `onto_stack`:
// the moved items translate so the moved item is centred on the top item; a utensil put on a
// utensil also takes its axis.
Stack stackedResult(const TableState& state, ItemLocation moved, std::size_t onto_stack);
// The same for the items of `source` from `from_level` up, put onto `onto`, wherever they stand.
Stack stackedResult(const Stack& source, std::size_t from_level, const Stack& onto);

// Removes the grasped units; returns the items lifted, in target order, each bottom to top.
std::vector<Item> applyNominalGrasp(TableState& state, const Grasp& grasp);
void applyNominalPull(TableState& state, const Pull& pull);
void applyNominalStack(TableState& state, const StackMove& stack);
TableState applyNominal(const TableState& state, const Action& action);

// The state after the first part of a compound action (the pull or the stack), and the ids the
// action's final grasp lifts there (each target with everything above it); a bare pull or stack
// lifts nothing.
struct GraspTake {
  TableState before_grasp;
  std::vector<std::string> lifted;
};
GraspTake whatTheGraspTakes(const TableState& state, const Action& action);

// Where an item id is, or std::invalid_argument naming it.
ItemLocation requireLocation(const TableState& state, const std::string& id);

}  // namespace busboy
