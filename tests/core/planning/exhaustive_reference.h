// The tests' own optimum: a plain A* search over every sequence of actions the rules allow,
// written from planning/rules.h alone, with nothing of the consolidate planner's candidate
// generator (planning/trip_candidates.h), so that it can judge it.
//
// The action space in a state, each from the rules:
//  - a single grasp of every graspable unit: every stack from any level up whose lip spread fits
//    the jaws (so a stack's top part too);
//  - a multi-object grasp of every two such units in different stacks that the rules allow;
//  - a bare pull of every whole stack toward every other, and a pull-grasp of the two after it;
//  - a bare stack of every unit onto every other stack, and a stack-grasp after it: a grasp of
//    the result from any level at or below the stack it went onto, alone or with any unit of
//    another stack.
// Rim angle: one per grasp and pick (angle 0). With SimpleTimeModel an action's seconds do not
// depend on it (a grasp's time is fixed; a stack's travel from pick to place is the moved
// unit's displacement whatever the rim point), nor does its outcome or whether the rules allow
// it; the test ExhaustiveReference.RimAnglesChangeNeitherCostNorOutcome checks this.
//
// Bound: every action removes at most a fixed number of stacks from the table for at least a
// fixed number of seconds (see minSecondsPerStack), and the table is clear only with no stack
// left, so (stacks left) x (least seconds per stack removed) never overestimates what is left:
// A* with it returns the least total.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"
#include "planning/planning_model.h"
#include "sim/time_model.h"

namespace busboy::test {

// The state as a memo key: every stack bottom to top with its items' exact poses, stacks
// sorted, so two orders of the same independent actions meet in one state.
std::string stateKey(const TableState& state);

// Every action the rules allow in `state` (see above), in a fixed order.
std::vector<Action> everyAllowedAction(const TableState& state, const PlanningModel& model);

// The least seconds any action of the simple time model spends per stack it takes off the
// table: single grasp 1, multi-object grasp and pull-grasp 2, bare stack 1, stack-grasp 2 or 3
// (with a neighbour), pull 0; travel and drag never below zero.
double minSecondsPerStack(const SimpleTimeModel::Parameters& p);

struct ReferenceOptimum {
  double value = 0.0;             // the least objective over every action sequence
  double expected_seconds = 0.0;  // the seconds of the sequence that achieves it
  std::vector<Action> actions;    // a sequence that achieves it, first first
  int trips = 0;                  // its actions that end in a grasp
  std::size_t states_expanded = 0;
};

// A* from `state` to the clear table, minimising the expected seconds under `cost` plus
// `trip_weight` per trip (1e6: the fewest trips first), with the bound's `seconds_per_stack`
// (at most minSecondsPerStack of the cost's time model; a trip's weight only adds to what is
// left, so the bound holds with it). Throws std::runtime_error after `max_expanded` states, or
// when no sequence clears the table.
ReferenceOptimum exhaustiveOptimum(const TableState& state, const PlanningModel& model,
                                   const ActionCost& cost, double seconds_per_stack,
                                   double trip_weight = 0.0, std::size_t max_expanded = 200000);

}  // namespace busboy::test
