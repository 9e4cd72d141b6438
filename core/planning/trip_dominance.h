// Which candidate trips a plan can do without, so the consolidate planner's exact search
// (planning/clearing_planner.h) looks at fewer of them and finds the same optimum.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "planning/stack_set_map.h"
#include "planning/trip_candidates.h"

namespace busboy {

// The least objective of never-blocked trips (that need no other stack either) that take
// exactly a set of stacks in two trips or more, one after the other, memoised per set: what
// undominatedTrips compares a candidate with.
class FreeSplits {
 public:
  // From the never-blocked ones of `trips`, `objective[c]` being candidate c's.
  FreeSplits(const std::vector<TripCandidate>& trips, const std::vector<double>& objective);
  FreeSplits(const FreeSplits&) = delete;
  FreeSplits& operator=(const FreeSplits&) = delete;
  FreeSplits(FreeSplits&&) = default;
  FreeSplits& operator=(FreeSplits&&) = default;
  ~FreeSplits() = default;

  // Infinite when no such trips take `set`.
  double split(StackSet set);
  // One more never-blocked trip, taking `set` for `objective`: before the first split only
  // (std::logic_error after it, whose memo it would change).
  void addTrip(StackSet set, double objective);

 private:
  double any(StackSet set);

  StackSetMap<double> one_trip_;
  StackSetMap<double> split_;
  // The sets of one_trip_ with each one's least objective, by their lowest stack, made at the
  // first split: a split is the trip that takes the set's lowest stack and the rest after it,
  // and there are far fewer such trips than parts of a set of many stacks.
  std::vector<StackSet> sets_;
  std::array<std::vector<std::pair<StackSet, double>>, 64> by_lowest_{};
  bool indexed_ = false;
};

// The indices of the candidates that no other trips dominate, in their order. `objective[c]` is
// what the search minimises for candidate c (its expected seconds, plus a weight per trip for
// the fewest trips), the same size as `all`. A candidate is dominated when
//  - trips that are never blocked take exactly its stacks, in two or more trips one after the
//    other, for no more in all; or
//  - another candidate takes the same stacks for no more, waits for no stack it does not wait
//    for and needs no stack it does not need (of two equal ones the first is kept).
// Either stands in for it at its place in any plan: its blockers are gone there, and the stacks
// left afterwards are the same. So a best plan over the rest is a best plan over all.
std::vector<std::size_t> undominatedTrips(const std::vector<TripCandidate>& all,
                                          const std::vector<double>& objective);

}  // namespace busboy
