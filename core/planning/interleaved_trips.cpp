// Interleaved pairs of trips (see planning/trip_candidates.h): a bare stack or pull of i onto or
// toward j, then a whole trip `between` of other stacks, then the rest of a trip `end` that the
// bare action begins, which between's stacks were in the way of. Neither trip can go first on
// its own: end waits for between's stacks, and between waits for i, or takes the stack j that
// end's bare pull goes toward (a fork pulled toward another, out of the way of its later pull
// to a third, then that other fork's trip, then the pull-grasp with the third). The subset
// search takes a blocking stack as gone only once its trip is over, and a needed one as there
// until then, so it cannot order them; as one candidate of two trips, which takes both trips'
// stacks and costs both, it can. The pair's `needs` hold when it starts; between may take the
// stack end's first action, a bare pull, went toward, but not one a later bare pull of end goes
// toward, which must still be there when that pull goes (tests/core/planning/
// test_plan_validity.cpp: such a pair once made findOptimum's plan one the rules refuse).
//
// Why these are all the pairs a plan needs: when end does not wait for between's stacks, end
// then between goes wherever the pair goes, for the same time, and when between neither waits
// for i nor takes what end needs, between then end does. Not a proof, for two cases (restrictions
// without a proof, trip_candidates.h): end may take a stack that between needs, which neither
// order allows; and a trip the builder left out as dominated (one that takes the same stacks for
// no more, waits for no more and needs nothing) is not stood in for in a pair by what dominates
// it, whose bare action may not clear between's way (optimum_scan, six items, seed 4, within
// 0.30 m, draw 5718: f5 stacked onto f3 out of a bowl's pull toward b2, the pull, f4 onto the
// two and the three grasped with b2, then the bowl's grasp; findOptimum is 2.8% above it;
// f4 onto f3 first, then f5 onto f4, dominates that fork trip).
#include <algorithm>
#include <optional>
#include <variant>
#include <vector>

#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning/trip_builder.h"

namespace busboy::trip_builder {

bool allowedInOrder(TableState at, const std::vector<Action>& actions, const PlanningModel& model) {
  for (const Action& action : actions) {
    if (!isAllowed(action, at, model)) return false;
    at = applyNominal(at, action);
  }
  return true;
}

void CandidateBuilder::addInterleaved(const std::vector<std::optional<ActionEstimate>>& costs) {
  // The trips that can go between, by the stacks that block them and that they take.
  std::vector<std::vector<std::size_t>> blocked_by(n_);
  std::vector<std::vector<std::size_t>> taking(n_);
  // Not the trips of a split stack's top part (part_trips.cpp), whose bits no stack has.
  const StackSet observed = allStacks(n_);
  for (std::size_t t = 0; t < out_.size(); ++t) {
    if (out_[t].trips != 1 || (out_[t].takes & ~observed) != 0) continue;
    for (const std::size_t k : members(out_[t].blocked_by)) blocked_by[k].push_back(t);
    for (const std::size_t k : members(out_[t].takes)) taking[k].push_back(t);
  }
  for (std::size_t s = 0; s < bare_starts_.size(); ++s) {
    if (!costs[s]) continue;
    std::vector<std::size_t> between = blocked_by[bare_starts_[s].i];
    const std::vector<std::size_t>& more = taking[bare_starts_[s].j];
    between.insert(between.end(), more.begin(), more.end());
    std::sort(between.begin(), between.end());
    between.erase(std::unique(between.begin(), between.end()), between.end());
    addInterleavedAfter(s, between);
  }
}

StackSet CandidateBuilder::neededAfterFirst(const TripCandidate& trip) const {
  StackSet out = 0;
  for (std::size_t a = 1; a < trip.actions.size(); ++a) {
    if (const auto* pull = std::get_if<Pull>(&trip.actions[a]))
      out |= stackBit(requireLocation(state_, pull->toward).stack);
  }
  return out;
}

void CandidateBuilder::addInterleavedAfter(std::size_t s,
                                           const std::vector<std::size_t>& goes_between) {
  const auto begun = by_start_.find(s);
  if (begun == by_start_.end()) return;
  const std::vector<std::size_t> ends = begun->second;  // add() below grows out_
  std::vector<StackSet> needed_later;  // by each end, the stacks it needs after its first action
  needed_later.reserve(ends.size());
  for (const std::size_t u : ends) needed_later.push_back(neededAfterFirst(out_[u]));
  const BareStart& start = bare_starts_[s];
  const StackSet moved = stackBit(start.i);
  const StackSet pair = moved | stackBit(start.j);
  for (const std::size_t t : goes_between) {
    // Trips that i blocks or that take j (goes_between), and that can go once i has moved:
    // they must not take a stack the bare action waits for, nor i; j they may take after a
    // pull (whose trip need not take it), else it stays where it is until end's last action
    // and must not be in their way, as i must not be where the bare action puts it (checked
    // last, once some pair could pay).
    const StackSet between_takes = out_[t].takes;
    const StackSet between_waits = out_[t].blocked_by & ~moved;
    const bool clears_i = (out_[t].blocked_by & moved) != 0;
    if ((between_takes & moved) != 0 || (between_takes & start.blocked) != 0 ||
        (out_[t].needs & pair) != 0)
      continue;
    if ((between_takes & pair) == 0 && (out_[t].blocked_by & stackBit(start.j)) != 0) continue;
    std::optional<bool> goes;  // whether between goes after the bare action
    for (std::size_t e = 0; e < ends.size(); ++e) {
      const std::size_t u = ends[e];
      const StackSet end_takes = out_[u].takes;
      const StackSet end_waits = out_[u].blocked_by;
      // Only when end waits for between's stacks (else end then between serves) and between
      // waits for i or takes what end needs (else between then end serves); and between must
      // not wait for end's other stacks, which stay until end is over.
      // Nor may between take a stack that a bare pull of end's after the first goes toward.
      const bool between_first = !clears_i && (between_takes & out_[u].needs) == 0;
      if ((end_takes & between_takes) != 0 || (end_waits & between_takes) == 0 || between_first ||
          (between_waits & end_takes) != 0 || (between_takes & needed_later[e]) != 0)
        continue;
      const StackSet takes = end_takes | between_takes;
      const StackSet waits = (end_waits | between_waits) & ~takes;
      const double seconds = out_[u].expected_seconds + out_[t].expected_seconds;
      const StackSet needs = (out_[u].needs | out_[t].needs) & ~takes;
      if (useless(takes, seconds, waits, needs)) continue;
      if (!goes) {
        goes = allowedInOrder(applyNominal(only(members(between_takes | pair)), start.first),
                              out_[t].actions, model_);
      }
      if (!*goes) break;
      TripCandidate both;
      const TripCandidate& end = out_[u];
      const TripCandidate& between = out_[t];
      both.actions.push_back(end.actions.front());
      both.estimates.push_back(end.estimates.front());
      both.actions.insert(both.actions.end(), between.actions.begin(), between.actions.end());
      both.estimates.insert(both.estimates.end(), between.estimates.begin(),
                            between.estimates.end());
      both.actions.insert(both.actions.end(), end.actions.begin() + 1, end.actions.end());
      both.estimates.insert(both.estimates.end(), end.estimates.begin() + 1, end.estimates.end());
      both.expected_seconds = seconds;
      both.takes = takes;
      both.blocked_by = waits;
      both.items = end.items + between.items;
      both.trips = 2;
      both.needs = needs;
      add(std::move(both));
    }
  }
}

}  // namespace busboy::trip_builder
