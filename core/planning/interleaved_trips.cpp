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
// Why these are all the pairs a plan needs: when end neither waits for between's stacks nor
// takes one between needs, end then between goes wherever the pair goes, for the same time, and
// when between neither waits for i nor takes what end needs, between then end does. A trip the
// builder left out as dominated on its own (another takes the same stacks for no more, waits for
// no more and needs no more) may still end a pair, as what dominates it starts with another bare
// action, which may not clear between's way (optimum_scan, six items, seed 4, within 0.30 m,
// draw 5718: f5 stacked onto f3, out of the corridor of b0's pull toward b2, the pull and b0's
// grasp with b1, then f4 onto the two forks and the three grasped with b2; f4 onto f3 first, then
// f5 onto f4, dominates that fork trip and leaves f5 in the corridor). With pair_ends such ends
// are built (addPairEnds) where between waits for i and needs a stack the end takes: then neither
// what dominates the end nor between can go first whole. Not a proof where the end instead waits
// for between's stacks and so does what dominates it (a restriction, trip_candidates.h).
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
    addInterleavedAfter(s, between, *costs[s]);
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

std::vector<std::size_t> CandidateBuilder::pairBetween(
    std::size_t s, const std::vector<std::size_t>& goes_between) const {
  // Trips that i blocks or that take j (goes_between), and that can go once i has moved:
  // they must not take a stack the bare action waits for, nor i; j they may take after a
  // pull (whose trip need not take it), else it stays where it is until end's last action
  // and must not be in their way, as i must not be where the bare action puts it (checked
  // last, once some pair could pay).
  const BareStart& start = bare_starts_[s];
  const StackSet moved = stackBit(start.i);
  const StackSet pair = moved | stackBit(start.j);
  std::vector<std::size_t> out;
  for (const std::size_t t : goes_between) {
    const StackSet between_takes = out_[t].takes;
    if ((between_takes & moved) != 0 || (between_takes & start.blocked) != 0 ||
        (out_[t].needs & pair) != 0)
      continue;
    if ((between_takes & pair) == 0 && (out_[t].blocked_by & stackBit(start.j)) != 0) continue;
    out.push_back(t);
  }
  return out;
}

bool CandidateBuilder::endCouldPay(StackSet takes, double seconds, StackSet blocked,
                                   StackSet needs) {
  const StackSet moved = stackBit(bare_starts_[pair_ends_->start].i);
  for (const std::size_t t : *pair_ends_->between) {
    const TripCandidate& between = out_[t];
    const StackSet between_waits = between.blocked_by & ~moved;
    if ((between.takes & takes) != 0 || (between_waits & takes) != 0 ||
        (between.needs & takes) == 0)
      continue;
    const StackSet both = takes | between.takes;
    if (!uselessAlone(both, seconds + between.expected_seconds, (blocked | between_waits) & ~both,
                      (needs | between.needs) & ~both))
      return true;
  }
  return false;
}

void CandidateBuilder::addPairEnd(TripCandidate candidate) {
  // One that a trip of the same bare start stands in for, taking the same stacks for no more
  // and waiting for and needing no more, makes no pair that one does not make for no more.
  const auto begun = by_start_.find(pair_ends_->start);
  if (begun != by_start_.end() &&
      std::any_of(begun->second.begin(), begun->second.end(), [&](std::size_t u) {
        return out_[u].takes == candidate.takes &&
               out_[u].expected_seconds <= candidate.expected_seconds &&
               (out_[u].blocked_by & ~candidate.blocked_by) == 0 &&
               (out_[u].needs & ~candidate.needs) == 0;
      }))
    return;
  pair_ends_->made.push_back(std::move(candidate));
}

void CandidateBuilder::addPairEnds(std::size_t s, const std::vector<std::size_t>& between,
                                   const ActionEstimate& cost, std::vector<TripCandidate>& made) {
  PairEnds ends{s, &between, {}};
  pair_ends_ = &ends;
  addBuiltTrips(bare_starts_[s], cost);
  pair_ends_ = nullptr;
  made = std::move(ends.made);
}

void CandidateBuilder::addInterleavedAfter(std::size_t s,
                                           const std::vector<std::size_t>& goes_between,
                                           const ActionEstimate& cost) {
  const std::vector<std::size_t> between_trips = pairBetween(s, goes_between);
  if (between_trips.empty()) return;
  const auto begun = by_start_.find(s);
  // The ends: the trips the bare start began (indices into out_, which add() below grows), then
  // with pair_ends those the builder left out as dominated (indices past out_'s, into `more`).
  std::vector<std::size_t> ends;
  if (begun != by_start_.end()) ends = begun->second;
  std::vector<TripCandidate> more;
  if (options_.pair_ends) {
    // The trips between that i blocks and that need a stack: only an end that takes one is
    // built (endCouldPay), as neither trip can then go first whole.
    std::vector<std::size_t> clearing;
    const StackSet moved_i = stackBit(bare_starts_[s].i);
    for (const std::size_t t : between_trips) {
      if ((out_[t].blocked_by & moved_i) != 0 && out_[t].needs != 0) clearing.push_back(t);
    }
    if (!clearing.empty()) addPairEnds(s, clearing, cost, more);
  }
  if (ends.empty() && more.empty()) return;
  const std::size_t more_from = out_.size();
  for (std::size_t m = 0; m < more.size(); ++m) ends.push_back(more_from + m);
  const auto end_at = [&](std::size_t u) -> const TripCandidate& {
    return u < more_from ? out_[u] : more[u - more_from];
  };
  std::vector<StackSet> needed_later;  // by each end, the stacks it needs after its first action
  needed_later.reserve(ends.size());
  for (const std::size_t u : ends) needed_later.push_back(neededAfterFirst(end_at(u)));
  const BareStart& start = bare_starts_[s];
  const StackSet moved = stackBit(start.i);
  const StackSet pair = moved | stackBit(start.j);
  for (const std::size_t t : between_trips) {
    const StackSet between_takes = out_[t].takes;
    const StackSet between_waits = out_[t].blocked_by & ~moved;
    const bool clears_i = (out_[t].blocked_by & moved) != 0;
    std::optional<bool> goes;  // whether between goes after the bare action
    for (std::size_t e = 0; e < ends.size(); ++e) {
      const TripCandidate& end = end_at(ends[e]);
      const StackSet end_takes = end.takes;
      const StackSet end_waits = end.blocked_by;
      // Only when end waits for between's stacks or takes one between needs (else end then
      // between serves), and between waits for i or takes what end needs (else between then
      // end serves); and between must not wait for end's other stacks, which stay until end is
      // over. Nor may between take a stack that a bare pull of end's after the first goes toward.
      const bool end_first = (end_waits & between_takes) == 0 && (end_takes & out_[t].needs) == 0;
      const bool between_first = !clears_i && (between_takes & end.needs) == 0;
      if ((end_takes & between_takes) != 0 || end_first || between_first ||
          (between_waits & end_takes) != 0 || (between_takes & needed_later[e]) != 0)
        continue;
      const StackSet takes = end_takes | between_takes;
      const StackSet waits = (end_waits | between_waits) & ~takes;
      const double seconds = end.expected_seconds + out_[t].expected_seconds;
      const StackSet needs = (end.needs | out_[t].needs) & ~takes;
      if (useless(takes, seconds, waits, needs)) continue;
      if (!goes) {
        // With the stacks between needs: a bare pull of its own goes toward one.
        const StackSet there = between_takes | pair | out_[t].needs;
        goes = allowedInOrder(applyNominal(only(members(there)), start.first), out_[t].actions,
                              model_);
      }
      if (!*goes) break;
      const TripCandidate& between = out_[t];
      TripCandidate both;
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
