// The trips the consolidate planner chooses from, each with its cost, the stacks of the observed
// table it takes and the stacks that must be gone before the rules allow it:
//  - every allowed action that ends in a grasp of whole stacks: single grasp, multi-object
//    grasp, pull-grasp, stack-grasp, and a stack-grasp whose grasp also takes a stack beside
//    the result;
//  - a stack built over two actions: a bare stack of one stack onto another, then a
//    stack-grasp of a third onto the result (alone or with a neighbour) or a pull-grasp of the
//    result and a third. For the least time only where the bare stack costs less than carrying
//    the stacked unit to the bin alone (with the project's time model, when the bin is far:
//    about 12.5 s against 10.5 s for a trip at no bin delay, 20.5 s at 5 s).
//
// Why this is enough to search over: a trip only removes stacks of the observed table, so every
// state a plan of trips passes through is the observed table less some of its stacks; the same
// action keeps the same geometry and cost in each (costs depend on the stacks an action touches
// only); and a rule that refuses an action because of other items (a pull's corridor, a stacked
// unit's footprint) refuses it for each blocking stack on its own. A bare pull is left out: a
// pull is worth its time only when the grasp of the two follows, as a pull-grasp.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"
#include "planning/planning_model.h"

namespace busboy {

// One bit per stack of the observed state (stack index k is bit k); at most 64 stacks.
using StackSet = std::uint64_t;
constexpr std::size_t kMaxPlannedStacks = 64;

struct TripCandidate {
  // In execution order: a bare stack that builds the unit (for a built stack), then the action
  // that ends in the grasp; each with its cost in the state it is executed in.
  std::vector<Action> actions;
  std::vector<ActionEstimate> estimates;
  double expected_seconds = 0.0;  // the sum of the estimates' expected seconds
  StackSet takes = 0;             // the stacks the trip lifts into the bin
  StackSet blocked_by = 0;        // stacks whose presence makes the rules refuse it
  int items = 0;                  // items it lifts
};

struct CandidateOptions {
  int rim_angles = 8;  // rim points tried for a dish grasp, evenly spaced over the circle
  // Each stack is combined with at most this many others, the nearest (so every pair on a
  // table the planner solves exactly; on larger ones a stack is not combined with far ones).
  int pair_neighbours = 13;
  // Stacks built over two actions (see above), with the built stack's nearest
  // build_partners stacks as the third.
  bool build_stacks = true;
  int build_partners = 3;
  // Build only where the bare stack is cheaper than a single trip of the unit (off for the
  // fewest trips, which time does not decide).
  bool build_only_when_cheaper = true;
};

// Every candidate trip of `state`. Throws std::invalid_argument for more than 64 stacks, and
// std::runtime_error when some stack cannot even be grasped on its own.
std::vector<TripCandidate> tripCandidates(const TableState& state, const PlanningModel& model,
                                          const ActionCost& cost, const CandidateOptions& options);

inline int stackCount(StackSet set) { return std::popcount(set); }
inline StackSet stackBit(std::size_t stack) { return StackSet{1} << stack; }

}  // namespace busboy
