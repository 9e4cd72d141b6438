// The trips the consolidate planner chooses from, each with its cost, the stacks of the observed
// table it takes and the stacks that must be gone before the rules allow it:
//  - every allowed action that ends in a grasp of whole stacks: single grasp, multi-object
//    grasp, pull-grasp, stack-grasp, and a stack-grasp whose grasp also takes a stack beside
//    the result;
//  - trips of two actions (built_trips.cpp): a bare stack of i onto j, then with a partner k
//    of j: k onto the built unit or the built unit onto k (grasped alone or with a neighbour),
//    a neighbour of j onto k grasped with the built unit, a multi-object grasp of the built
//    unit and k, or a pull-grasp of the two either way; or a bare pull of i toward j, then a
//    multi-object grasp of i and a partner k, a pull-grasp of i and k either way, k onto i
//    or onto j grasped with the other, or j onto i grasped with a neighbour of i, and with
//    stacks_beside_pull any k onto another stack m, grasped with i where the pull left it. A
//    second action that the other stacks refuse waits for each stack that refuses it alone, as
//    a first action does; a trip after a bare pull that does not take j needs it on the table
//    (TripCandidate::needs);
//  - chained trips of three actions (chained_trips.cpp): a bare stack of i onto j, then any
//    trip of two actions above, in the state after it, that takes the unit it built, among i,
//    j and the chain_partners stacks nearest to j (two bare stacks in a chain or side by side,
//    then the grasp of what they built), or, with far_pulls, that starts with a bare pull of a
//    stack from beyond them which then reaches the unit, or, with far_chain_stacks, a bare stack
//    of one from beyond them onto one of them, grasped with the unit; and, with chain_pulls, a bare
//    pull of i toward j, then j stacked onto i where the pull left it or a stack of k onto m, two
//    others, where m lies within the jaws' reach of i, then any grasp that takes i with the result;
//  - interleaved pairs of two trips (interleaved_trips.cpp): a bare stack or pull, a whole trip
//    that it clears the way for or that takes the stack a bare pull went toward, then the rest
//    of the bare action's own trip, which that trip's stacks were in the way of;
//  - with part_grasps, trips of part of a stack (part_trips.cpp): each stack of two items or more
//    is split into its top item and the rest, each with a bit of its own (a trip of the whole
//    stack takes both). The top is grasped alone, with another stack, stacked onto another and
//    grasped with it (alone, with a stack near it, or with the rest it came from), grasped from
//    the top after a stack onto it, or taken as the partner of a stack-grasp; the rest is
//    cleared by the trips of one action (two with rest_trips_of_two) of the table without its
//    top, which wait for the top's bit.
//
// Why trips over the observed stacks are enough to search over: a trip only removes stacks of
// the observed table (or a split stack's top, part_trips.cpp says why its bit is enough), so
// every state a plan of trips passes through is the observed table less some of its stacks; the
// same action keeps the same geometry and cost in each (costs depend on the stacks an action
// touches only); and a rule that refuses an action because of other items (a pull's corridor, a
// stacked unit's footprint) refuses it for each blocking stack on its own. So the candidates of any
// such later state are candidates here, with the stacks they wait for, as long as no partner is cut
// off as too far: pair_neighbours (13) reaches every other stack of a table the exact search solves
// (14 stacks at most), and findOptimum takes every stack as a build partner and every bare stack
// whatever it costs.
//
// Pruning that keeps the optimum: a trip is left out, before its last action is planned, when
// another takes the same stacks for no more than the trip's first actions plus the least its
// last action can cost (ActionCost::leastSeconds, a bound every estimate is checked against)
// and waits for no stack the trip does not (trip_dominance.h says why such a trip never serves
// a plan).
//
// Not searched, restrictions without a proof, each checked against the tests' exhaustive
// search (tests/core/planning/exhaustive_reference.h), which has none of them:
//  - of part of a stack, all but the trips above: a split below the top item, a top part in a
//    trip of more than one action or pulled, a rest split again, the rest's trips of two
//    actions unless rest_trips_of_two, and a stack that refuses a trip only by its top while
//    its rest stays (its rest's bit waits as the whole stack did);
//  - trips of more than three actions, chains that start with a bare pull but for the ones
//    above, and chain partners beyond the chain_partners nearest but far pulls and stacks (each
//    only where it costs less than its stack's own trip, and after a far stack only the grasps
//    of the two): a bare stack can pay for the grasp height it adds although it costs more than
//    a trip, so none of these is dominated either; after a bare pull of i toward j, j onto i
//    grasped alone and i onto j;
//  - more than one trip between a bare action and the rest of its trip, a trip between that
//    itself starts with a bare action of a trip still to end, and a trip planned where another
//    trip's bare action has moved a stack (a bowl pulled toward another where a bare pull of a
//    second trip left that one: 1.8% on one of the 17,000 scan tables); and a pair whose end
//    is dominated on its own, waits for between's stacks and takes none that between needs
//    (pair_ends builds the ends that take one, interleaved_trips.cpp).
// Consolidate's own options (chain_only_when_cheaper, chain_pulls off, build_partners 4) restrict
// it further, for the time of a decision; findOptimum lifts them. far_stacks keeps the partners
// of build_partners from mattering where the evaluation found they did: with noise off,
// consolidate had been above findOptimum by more than 0.5% on 6 of the 400 runs of Tiers 1 and
// 2 (100 scenes each, both time models), by up to 4.6%, each with a stack moved onto another
// from beyond the four nearest; with it, on none (tests/core/planning/test_far_stacks.cpp).
// chain_only_when_cheaper lets a bare stack that costs at least a trip of what it moves start a
// chain only where it opens a multi-object grasp window: when the rest of the chain could go as
// well with j as it was, i's own trip and that rest cost no more; the window is where that fails.
// On one of the 3554 random tables below, a cup stacked into a bowl (dearer than the cup's trip)
// raised the bowl's grasp height to a cup's, and the least time took all four items in that one
// trip; consolidate had been 0.62% slower without it (tests/core/planning/test_bare_chains.cpp).
// Lifting the rule whole made the 2000-episode evaluation take 16 s, not 10 s; the exception costs
// it about 0.5 s. The window can also open on the unit's way: on a table of three bowls and three
// forks (found by tests/core/planning/optimum_scan.cpp, six items, seed 2, within 0.34 m) a fork
// stacked onto another went with it onto a third fork, and the three were grasped with a bowl
// pulled beside them, whose window two forks on the third did not reach; consolidate had been 6.2%
// above the least time without that case, and is now at findOptimum's time (0.1 s of the
// evaluation). What the chains found: on a bowl and four forks the least time can stack forks onto
// forks twice, each stack raising the forks' grasp height by a utensil's thickness, before one
// stack-grasp that takes the four with the bowl; without chained trips 23 of 80 random such
// tables (tests/core/planning/test_bare_chains.cpp) were cleared faster than by any plan of
// these candidates, by up to 0.79%, and now none is. The exhaustive search finds no scene where
// the restrictions lose among the 1110 it checks, of 4 to 7 items (210 of 14 kinds, 300 dense
// ones with stacks, 600 with a cup or a fork lying in a bowl beside loose ones of their kinds,
// built so that the top part alone could pay; no reference plan takes part of a stack), nor on
// those 80 tables. Where the least time needs an interleaved pair: a cup stacked into a bowl
// clears the corridor of a fork's pull, the pull-grasp goes, then the bowl is pulled to a cup
// (found on 3 of 4079 random tables, up to 1.1% faster than any plan without pairs); a fork
// pulled toward another, that other fork's trip, then the first one's pull-grasp with a third
// from where it was pulled to (0.80% faster on 1 of another 3554 random tables of a bowl or two
// with cups and forks, 4 or 5 items within 0.26 m). Where it needs a pull before a stack: on
// 2 of 5391 such tables within 0.30 m, a bowl pulled toward another, which is then stacked
// into it and grasped with a cup (0.43% faster), and on 2 of 7321 within 0.34 m the same pull
// and stack, then a fork stacked onto them and grasped with the cup (0.37% faster; consolidate
// found it by replanning after the pull and came in below findOptimum). On all 19816 tables of
// those four draws findOptimum now finds the least time, and consolidate takes it.
// The restrictions do lose on other tables. tests/core/planning/optimum_scan.cpp runs the same
// checks on as many random tables as asked. On 1000 tables of six items (seed 1, within 0.26 m)
// findOptimum was above the least time on 5, by up to 4.1%, where the least time pulls a bowl,
// stacks a fork onto another that the bowl now reaches, then a third onto those, and grasps the
// three with the bowl; with that chain after a pull it is above on 4, by up to 1.8% (three bare
// actions of two trips interleaved: a bowl pulled toward another, a fork stacked onto a fork, a
// third bowl pulled toward the pulled one, the two bowls grasped, then the forks' stack-grasp
// with the third bowl). Consolidate, which then made no chains after a pull, was 4.1% above the
// least time on that table; it now makes them where they open a grasp window (chain_pulls) and
// takes the least time there (tests/core/planning/test_pull_chains.cpp). On 5000 tables with
// a cup or fork lying in a dish (seed 4, within 0.30 m) findOptimum was above on 9, by up to
// 3.2%: the least time grasps or moves the top part of a stack (a cup taken out of its bowl onto
// another cup and grasped with a third, the bowl then grasped with a bowl); with part_grasps it
// is exact on all of them, and on the 5000 of seed 3 within 0.22 m, and consolidate too
// (tests/core/planning/test_part_grasps.cpp). On 5000 loose tables
// within 0.38 m (seed 5) consolidate came in 0.036% below findOptimum on one, with a trip of four
// actions (two bare stacks, a pull, a stack-grasp) that it found by replanning after the first.
// stacks_beside_pull paid on 2 of 1000 six-item tables of an earlier draw within 0.34 m, up to 1.5%
// faster (tests/core/planning/test_bare_chains.cpp), and on the scan's 1000 within 0.34 m (seed 2)
// it took consolidate from 5.3% and 2.0% above the least time to it on two. On 1000 six-item
// tables within 0.30 m (seed 4) an interleaved pair whose end is dominated on its own
// (pair_ends) took findOptimum and consolidate from 2.8% above the least time to it
// (tests/core/planning/test_pair_ends.cpp), and a cup stacked into a cup from beyond a chain's
// nearest (far_chain_stacks) took findOptimum from 0.20% above to it (test_far_pulls.cpp);
// findOptimum is exact on all 1000 of seed 4 and of seed 2 (within 0.34 m). The same scan found
// findOptimum's plans refused by the rules on 6 of its 1000 six-item tables (seed 1), each an
// interleaved pair: its trip between took the stack a later bare pull went toward, or its end
// was a trip that waits for a stack it takes itself (interleaved_trips.cpp, add() in
// trip_candidates.cpp); tests/core/planning/test_plan_validity.cpp plays every plan the tests
// check, step by step, against the rules.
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
  // In execution order: the bare stacks or pull that prepare the grasp (none, one, or for a
  // chained trip two), then the action that ends in the grasp; each with its cost in the state
  // it is executed in.
  std::vector<Action> actions;
  std::vector<ActionEstimate> estimates;
  double expected_seconds = 0.0;  // the sum of the estimates' expected seconds
  StackSet takes = 0;             // the stacks the trip lifts into the bin
  StackSet blocked_by = 0;        // stacks whose presence makes the rules refuse it
  int items = 0;                  // items it lifts
  // Trips to the bin: 2 for an interleaved pair (interleaved_trips.cpp), a bare action, a whole
  // trip it clears the way for, then the rest of the bare action's own trip.
  int trips = 1;
  // Stacks it does not take that must still be on the table when it goes: the stack a bare pull
  // goes toward, when the grasp after it takes other stacks.
  StackSet needs = 0;
};

struct CandidateOptions {
  int rim_angles = 8;  // rim points tried for a dish grasp, evenly spaced over the circle
  // Each stack is combined with at most this many others, the nearest (so every pair on a
  // table the planner solves exactly; on larger ones a stack is not combined with far ones).
  int pair_neighbours = 13;
  // Trips of two actions (see above), with the build_partners stacks nearest to the built or
  // pulled stack as the third (findOptimum: every stack).
  bool build_stacks = true;
  int build_partners = 4;
  // A stack moved onto another where the trip's grasp takes it may come from anywhere on the
  // table, beyond the build_partners nearest: after a bare stack, the unit it built onto any
  // other stack, grasped alone or with a stack near that one; after a bare pull, any stack onto
  // one the pulled stack now reaches (stacks_beside_pull). Off beyond the exact search.
  bool far_stacks = true;
  // A chain's bare stack of i onto j may also be followed by a bare pull of a stack p from
  // beyond j's chain_partners nearest, toward any q, that leaves p within the jaws' reach of the
  // unit, or of one of those stacks the unit then goes onto, within one height window with the
  // result: a far bowl pulled toward another, across the table, to be grasped with a stack of
  // forks (CandidateBuilder::farPulls). With chain_only_when_cheaper, only in the chains that a
  // trip among the nearest could pay for: far pulls alone start none (they cost consolidate
  // 0.3 s of the 2000-episode evaluation, for none of its runs; within those chains, nothing
  // measurable). Off beyond the exact search.
  bool far_pulls = true;
  // And by a bare stack of a stack p from beyond those nearest onto one of them, q, that leaves
  // q's grasp height within the window of the unit's, then a grasp of the two, a pull-grasp
  // either way or a multi-object grasp (CandidateBuilder::farStacks): a cup stacked into a cup
  // across the table, and the cup with a fork in it pulled toward the two. findOptimum turns it
  // on; for consolidate it changed none of the 2000-episode evaluation's runs and cost it 0.08 s.
  bool far_chain_stacks = false;
  // A bare stack that costs at least a single trip of the stacked unit is followed only by
  // pull-grasps (see built_trips.cpp; findOptimum turns this off).
  bool build_only_when_cheaper = false;
  // Nor does such a bare stack start a chained trip, unless it opens a multi-object grasp
  // window for one of j's chain_partners, to the unit it builds or to that unit stacked onto
  // another of them (above; findOptimum turns this off).
  bool chain_only_when_cheaper = true;
  // Trips of three actions (chained_trips.cpp): a bare stack of i onto j (see
  // chain_only_when_cheaper), then any trip of two actions above that takes the unit it built,
  // among i, j and the chain_partners stacks nearest to j. 0: none (planClearing makes none on a
  // table larger than the exact search solves).
  int chain_partners = 3;
  // Chained trips that start with a bare pull of i toward j, then j onto i or a stack beside i
  // (above), then any grasp that takes i from where the pull left it (findOptimum turns this
  // on). Off, a pull still starts them where it opens a multi-object grasp window: a stack of
  // one of j's chain_partners onto another m that i then reaches, and maybe a third onto those,
  // reaches i's grasp height window, and m alone does not. Every pull's chains cost a Tier 1
  // decision 15% and the 2000-episode evaluation about 1 s and changed none of its runs; the
  // window costs a decision nothing measurable and the evaluation 0.14 s.
  bool chain_pulls = false;
  // After a bare pull of i toward j, also a stack of k onto m, two other stacks, grasped with i
  // where the pull left it (findOptimum turns this on whatever the options say). It cost the
  // 2000-episode evaluation 0.27 s and a Tier 1 decision nothing measurable.
  bool stacks_beside_pull = true;
  // Interleaved pairs of trips (interleaved_trips.cpp): a bare stack or pull that moves a stack
  // out of another trip's way, that trip, then the rest of the bare action's trip, which the
  // other trip's stacks were in the way of. Off beyond the exact search, like the chains.
  bool interleave = true;
  // The ends of those pairs include the trips of two actions a bare start begins that are left
  // out on their own as another trip takes the same stacks for no more, and waits for and needs
  // no more: that one starts with another bare action, which may not clear the trip between's
  // way (interleaved_trips.cpp). Only where the trip between waits for the stack the bare action
  // moves and needs one the end takes. They cost the 2000-episode evaluation about 0.2 s (the
  // optimum of each scene) and a Tier 1 decision nothing measurable.
  bool pair_ends = true;
  // The candidates serve the least expected time alone (PlanObjective::ExpectedTime): a trip of
  // two actions is left out when never-blocked trips of one action take its stacks, in two or
  // more trips, for no more, and a chained trip when never-blocked trips of one or two actions
  // do. undominatedTrips would leave it out of such a plan's search anyway; here its blockers
  // are never sought, and mostly it is not even planned: a trip whose actions cost their kinds'
  // least already could not pay (planClearing sets it for that objective).
  bool least_time_only = false;
  // With least_time_only, the candidates also serve the fewest trips (findOptimum): a trip that
  // least_time_only would leave out is kept when no trip made before it takes the same stacks
  // and waits for no stack but some of those it waits for, whatever either costs. For the count
  // of trips any such trip stands in for it, so the fewest trips over these candidates are the
  // fewest over all of them; the least time among plans of that many trips is not kept.
  bool count_trips_too = false;
  // Grasps of part of a stack (part_trips.cpp): each stack of two items or more that can be
  // grasped whole is split into its top item and the rest below, each with a bit of its own
  // (the rest keeps the stack's bit; the top takes the next free one), while the bits stay within
  // kMaxPartBits. Its top is then also grasped alone, with another stack, stacked onto another
  // stack and grasped with it (and with a third, or with the rest it came from), grasped with a
  // stack just stacked onto it, or grasped as the partner of a stack-grasp; and the rest is
  // cleared by any trip of the table without the top, which waits for the top's bit. A trip of
  // the whole stack takes both bits. planClearing turns it off beyond the exact search.
  bool part_grasps = true;
  // The trips of a split stack's rest are of one action, and with this also of two: a builder of
  // its own over the table without the top makes them, taking the rest as one of the first three
  // stacks. findOptimum leaves it off too: on the 10,000 nested tables of optimum_scan and the 200
  // noise-off runs of Tier 2 it changed no optimum, and it cost the 2000-episode evaluation
  // 0.27 s (the optimum of each scene).
  bool rest_trips_of_two = false;
};

// The bits of a table's stacks and their top parts that the planner's exact search can hold (it
// keeps a value for each subset).
constexpr std::size_t kMaxPartBits = 20;

// Every candidate trip of `state`. Throws std::invalid_argument for more than 64 stacks, and
// std::runtime_error when some stack cannot even be grasped on its own.
std::vector<TripCandidate> tripCandidates(const TableState& state, const PlanningModel& model,
                                          const ActionCost& cost, const CandidateOptions& options);

inline int stackCount(StackSet set) { return std::popcount(set); }
inline StackSet stackBit(std::size_t stack) { return StackSet{1} << stack; }
// The first n stacks (all 64 for n of 64 or more).
inline StackSet allStacks(std::size_t n) {
  return n >= kMaxPlannedStacks ? ~StackSet{0} : (StackSet{1} << n) - 1;
}

}  // namespace busboy
