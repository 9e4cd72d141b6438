// The consolidate planner: the whole plan that clears a table in the least expected time (or
// in the fewest trips), over the candidate trips of planning/trip_candidates.h, with the cost
// of an ActionCost (the project's time model and failure probabilities, adapted in
// sim/time_model_cost.h).
//
// Search. A plan is a set of candidate trips that takes every stack once, in an order where
// each trip's blocking stacks are gone before it; its cost is the sum of the trips' expected
// seconds. With at most exact_stack_limit stacks it is solved exactly by dynamic programming
// over the subsets of stacks still on the table (memoised on that subset, which is the whole
// state). Both searches see only the candidates no others dominate (planning/trip_dominance.h),
// which leaves their optimum as it is. Larger tables get an anytime answer: greedy trips by
// cost per stack, improved by solving windows of nearby stacks exactly (each window once, however
// often it comes up), with the lower bound "every stack pays at least
// the cheapest share (cost / stacks taken) of a candidate that takes it", so the plan can say
// how far from optimal it may be.
#pragma once

#include <string>
#include <vector>

#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"
#include "planning/planning_model.h"
#include "planning/trip_candidates.h"

namespace busboy {

enum class PlanObjective {
  ExpectedTime,  // least expected seconds
  FewestTrips,   // fewest trips to the bin, then least expected seconds
};

struct PlannerOptions {
  // Tables with at most this many stacks are solved exactly (at most 20; a bad value is
  // std::invalid_argument).
  int exact_stack_limit = 14;
  // Anytime search: windows of at most this many stacks re-solved exactly, and how many
  // passes over the plan (a pass stops early when it improves nothing). Counts, not a clock,
  // so the answer is the same on every machine.
  int window_stacks = 12;
  int improvement_passes = 4;
  CandidateOptions candidates{};
  PlanObjective objective = PlanObjective::ExpectedTime;
};

struct PlanStep {
  Action action;
  ActionEstimate estimate;
  std::vector<std::string> binned;  // ids the step takes to the bin when it goes as planned
                                    // (none for a bare stack)
};

struct Plan {
  // In execution order: every step ends in one trip to the bin, but for the bare stacks that
  // build a unit a later step takes.
  std::vector<PlanStep> steps;
  double expected_seconds = 0.0;
  int trips = 0;
  int items = 0;
  // No plan of these candidates is faster (equal to expected_seconds when exact), seconds.
  double lower_bound_seconds = 0.0;
  bool exact = false;
  std::string method;  // "exact" or "anytime"

  // expected_seconds / lower_bound_seconds - 1 (0 when exact).
  double gapToBound() const;
  double objectsPerTrip() const { return trips > 0 ? static_cast<double>(items) / trips : 0.0; }
};

// The candidate options of the plans for `state`: the options' own, with no chained trips on a
// table larger than the exact search solves (they would cost a banquet's decision most of its
// time, and its anytime search does not need them).
CandidateOptions candidatesFor(const TableState& state, const PlannerOptions& options);
// findOptimum's candidates for `state`: on a table the exact search solves, `options` widened to
// every built stack, whatever it costs, with every stack as a partner, chains after pulls and
// far pulls; on a larger one, without chains, interleaved pairs, part grasps or far stacks.
// Both least_time_only and count_trips_too, since one set serves both objectives.
CandidateOptions optimumCandidates(const TableState& state, const PlannerOptions& options);

// The whole remaining plan for `state`, first step first: what the console shows and what the
// consolidate policy executes one step of. An empty table gives an empty plan. For the least
// expected time its candidates leave out, before their blockers are sought, the trips of two
// actions that the search would leave out (CandidateOptions::least_time_only).
Plan planClearing(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                  const PlannerOptions& options = {});
// The same over candidates already built for `state`.
Plan planFromCandidates(const TableState& state, const std::vector<TripCandidate>& candidates,
                        const PlannerOptions& options);

// The optimum of a scene under the same rules and cost: the least expected time and the
// fewest trips, each with the plan that achieves it, exact over the candidate trips up to
// exact_stack_limit stacks. There its candidates are the widest (trip_candidates.h): every bare
// stack whatever it costs, every stack a partner, chained trips from every bare stack, less
// those the least time does without (least_time_only, the rule undominatedTrips applies) unless
// no other trip takes their stacks (count_trips_too). Every trip consolidate takes at a later
// state that is the table less some of its stacks, planned with any options, is one of these
// candidates or has one that stands in for it; after a bare stack, consolidate's next trip of
// two actions makes with it a chained trip of these candidates when it takes the unit the bare
// stack built. So with noise off a run can beat this optimum only with a plan these candidates
// lack: a chain that goes on after a bare pull other than with chain_pulls' second actions, is
// longer than three actions or reaches beyond chain_partners, a bare action that moves a stack
// out of another trip's way before its own trip ends (trip_candidates.h says where that was seen),
// a grasp of part of a stack other than part_grasps' trips, or, once a stack's top is gone, a trip
// of its rest of more than one action (the state is then the table less a top, whose trips of
// the rest findOptimum has of one action: rest_trips_of_two is off).
// fewest_trips has the fewest trips over the same candidates; its time is the least among the
// plans of that many trips that the pruned candidates leave, which may be above the least among
// all of them (and the trips of a rest are pruned for the least time alone).
// With noise on, its expected seconds price in, per action, the outcome model's failure
// probabilities and one grasp of each failed unit where it stood, plus the drop penalty
// (sim/time_model_cost.h); not the failures of those retries, nor a replanned rest of the plan,
// so a run that fails less than expected, or drops items, can come in under it.
struct Optimum {
  Plan fastest;
  Plan fewest_trips;
};
Optimum findOptimum(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                    const PlannerOptions& options = {});

}  // namespace busboy
