#include "planning/trip_dominance.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace busboy {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

FreeSplits::FreeSplits(const std::vector<TripCandidate>& trips,
                       const std::vector<double>& objective) {
  if (objective.size() != trips.size()) {
    throw std::invalid_argument("FreeSplits: " + std::to_string(objective.size()) +
                                " objectives for " + std::to_string(trips.size()) + " candidates");
  }
  for (std::size_t c = 0; c < trips.size(); ++c) {
    if (trips[c].blocked_by != 0 || trips[c].needs != 0) continue;
    addTrip(trips[c].takes, objective[c]);
  }
}

void FreeSplits::addTrip(StackSet set, double objective) {
  if (split_.size() != 0)
    throw std::logic_error("FreeSplits: a trip added after splits were memoised");
  auto [value, added] = one_trip_.emplace(set, objective);
  if (added) sets_.push_back(set);
  if (!added) *value = std::min(*value, objective);
}

double FreeSplits::split(StackSet set) {
  if (set == 0) return kInfinity;
  if (const double* known = split_.find(set)) return *known;
  if (!indexed_) {
    for (const StackSet s : sets_)
      by_lowest_[static_cast<std::size_t>(std::countr_zero(s))].emplace_back(s, *one_trip_.find(s));
    indexed_ = true;
  }
  double best = kInfinity;
  // Every trip that takes the lowest stack and others of the set but not all, and the rest
  // after it.
  for (const auto& [part, objective] :
       by_lowest_[static_cast<std::size_t>(std::countr_zero(set))]) {
    if (part != set && (part & ~set) == 0) best = std::min(best, objective + any(set & ~part));
  }
  split_.emplace(set, best);
  return best;
}

double FreeSplits::any(StackSet set) {
  double best = kInfinity;
  if (const double* one = one_trip_.find(set)) best = *one;
  if (stackCount(set) > 1) best = std::min(best, split(set));
  return best;
}

std::vector<std::size_t> undominatedTrips(const std::vector<TripCandidate>& all,
                                          const std::vector<double>& objective) {
  FreeSplits splits(all, objective);
  // Same stacks taken: cheapest first, so one that another dominates comes after it.
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return all[a].takes != all[b].takes ? all[a].takes < all[b].takes : objective[a] < objective[b];
  });
  std::vector<std::size_t> kept;
  std::size_t group = 0;  // where the kept candidates taking the current set begin
  for (const std::size_t c : order) {
    if (group < kept.size() && all[kept[group]].takes != all[c].takes) group = kept.size();
    if (stackCount(all[c].takes) > 1 && !(objective[c] < splits.split(all[c].takes))) continue;
    const bool same_better = std::any_of(kept.begin() + static_cast<std::ptrdiff_t>(group),
                                         kept.end(), [&](std::size_t k) {
                                           return (all[k].blocked_by & ~all[c].blocked_by) == 0 &&
                                                  (all[k].needs & ~all[c].needs) == 0;
                                         });
    if (!same_better) kept.push_back(c);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace busboy
