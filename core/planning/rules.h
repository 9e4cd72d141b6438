// The allowability rules of the paper (Section IV-B), with the planned geometry of each allowed
// primitive. Each function either returns the primitive it allows or says why not.
//
//  - A single-object grasp is allowed on any unit whose lip spread fits the jaw height (every
//    stack the generators make, and the top item of any stack).
//  - A multi-object grasp of two units in different stacks is allowed when their grasp heights
//    differ by at most multi_grasp_height_threshold and the lateral distance between their
//    facing grasp points is below grasp_opening.
//  - A pull of stack A to stack B is allowed when a multi-object grasp of the two can follow
//    (heights within the threshold, and after the pull within the opening) and no other item
//    comes within corridor_clearance of the corridor A sweeps; A must end on the table.
//  - A stack of unit a onto stack b is allowed when r_a <= r_b on stackingRadius() (so a utensil
//    goes onto anything), the result keeps its lip spread within jaw_height, and it stays on the
//    table clear of every other item.
#pragma once

#include <cstddef>

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/planning_model.h"

namespace busboy {

Result<void> checkGraspUnit(const TableState& state, ItemLocation unit, const PlanningModel& model);
Result<void> checkMultiGrasp(const TableState& state, ItemLocation a, ItemLocation b,
                             const PlanningModel& model);
// Drag the whole stack `moved_stack` straight toward its place beside `toward_stack` (dishes:
// on the line of centres; a utensil: alongside the other, axis kept) until it first comes to
// rest pull_end_gap from it. A drag that meets it on the way stops there, and is refused when
// the two are then too far apart for a multi-object grasp.
Result<Pull> planPull(const TableState& state, std::size_t moved_stack, std::size_t toward_stack,
                      const PlanningModel& model);
// Lift `moved` (and what is above it), grasped at rim_angle, onto the top of `onto_stack`.
Result<StackMove> planStack(const TableState& state, ItemLocation moved, std::size_t onto_stack,
                            double rim_angle, const PlanningModel& model);

// Whether a whole action, compound ones included, obeys the rules in `state`: the same
// primitive the planner would produce (poses within 1e-6 m and rad), and for pull-grasp and
// stack-grasp a grasp that is allowed in the planned state after the first part and takes the
// items the first part brought together.
Result<void> isAllowed(const Action& action, const TableState& state, const PlanningModel& model);

}  // namespace busboy
