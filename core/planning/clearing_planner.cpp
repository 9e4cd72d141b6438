#include "planning/clearing_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "common/check.h"
#include "planning/nominal_outcome.h"
#include "planning/trip_dominance.h"

namespace busboy {
namespace {

// The exact search keeps a value per subset: 2^20 of them at most.
constexpr int kMaxExactStacks = static_cast<int>(kMaxPartBits);

// FewestTrips: one trip outweighs any difference in time.
constexpr double kTripWeight = 1e6;

double objectiveOf(const TripCandidate& c, PlanObjective objective) {
  return (objective == PlanObjective::FewestTrips ? kTripWeight * c.trips : 0.0) +
         c.expected_seconds;
}

// Whether a trip can go while `present` are on the table: its stacks are, so are the others
// it needs, and none it waits for is.
bool canGo(StackSet takes, StackSet blocked_by, StackSet needs, StackSet present) {
  return (takes & ~present) == 0 && (blocked_by & present) == 0 && (needs & ~present) == 0;
}

// Exact dynamic programming over the subsets of `universe` still on the table, with the
// candidates that take only stacks of it. Blockers and needed stacks outside the universe are
// ignored here; the caller orders the trips against them.
class SubsetSolver {
 public:
  SubsetSolver(const SubsetSolver&) = delete;
  SubsetSolver& operator=(const SubsetSolver&) = delete;
  SubsetSolver(SubsetSolver&&) = delete;
  SubsetSolver& operator=(SubsetSolver&&) = delete;
  ~SubsetSolver() = default;
  // Over the candidates `useful` (indices into `all`).
  SubsetSolver(const std::vector<TripCandidate>& all, const std::vector<std::size_t>& useful,
               StackSet universe, PlanObjective objective) {
    std::vector<int> local(64, -1);
    for (std::size_t k = 0; k < 64; ++k) {
      if (universe & stackBit(k)) local[k] = bits_++;
    }
    BUSBOY_CHECK(bits_ <= kMaxExactStacks,
                 "exact search over " + std::to_string(bits_) + " stacks is too large");
    const auto compress = [&](StackSet set) {
      StackSet out = 0;
      for (std::size_t k = 0; k < 64; ++k) {
        if ((set & stackBit(k)) && local[k] >= 0)
          out |= stackBit(static_cast<std::size_t>(local[k]));
      }
      return out;
    };
    by_lowest_.resize(static_cast<std::size_t>(bits_));
    for (const std::size_t c : useful) {
      if ((all[c].takes & ~universe) != 0) continue;
      const StackSet takes = compress(all[c].takes);
      by_lowest_[static_cast<std::size_t>(std::countr_zero(takes))].push_back(
          Local{c, takes, compress(all[c].blocked_by), compress(all[c].needs),
                objectiveOf(all[c], objective)});
    }
    const std::size_t states = std::size_t{1} << bits_;
    value_.assign(states, std::numeric_limits<double>::quiet_NaN());
    choice_.assign(states, nullptr);
    value_[0] = 0.0;
  }

  // The chosen candidates (indices into `all`) in an order the rules allow, and their sum.
  std::pair<std::vector<std::size_t>, double> solve() {
    const StackSet full = allStacks(static_cast<std::size_t>(bits_));
    const double total = best(full);
    std::vector<std::size_t> order;
    for (StackSet mask = full; mask != 0; mask &= ~choice_[mask]->takes)
      order.push_back(choice_[mask]->index);
    return {order, total};
  }

 private:
  struct Local {
    std::size_t index;
    StackSet takes;
    StackSet blocked_by;
    StackSet needs;
    double objective;
  };

  double best(StackSet mask) {
    if (!std::isnan(value_[mask])) return value_[mask];
    double result = std::numeric_limits<double>::infinity();
    const Local* chosen = nullptr;
    for (StackSet rest = mask; rest != 0; rest &= rest - 1) {
      for (const Local& c : by_lowest_[static_cast<std::size_t>(std::countr_zero(rest))]) {
        if (!canGo(c.takes, c.blocked_by, c.needs, mask)) continue;
        const double v = c.objective + best(mask & ~c.takes);
        if (v < result) {
          result = v;
          chosen = &c;
        }
      }
    }
    BUSBOY_CHECK(chosen != nullptr,
                 "no allowed trip clears a subset of the stacks (a single grasp always should)");
    choice_[mask] = chosen;
    return value_[mask] = result;
  }

  int bits_ = 0;
  std::vector<std::vector<Local>> by_lowest_;
  std::vector<double> value_;
  std::vector<const Local*> choice_;
};

// An order of the trips in which each one's blockers are gone before it and the stacks it
// needs are not, or nullopt.
std::optional<std::vector<std::size_t>> executionOrder(const std::vector<TripCandidate>& all,
                                                       std::vector<std::size_t> trips) {
  StackSet remaining = 0;
  for (const std::size_t t : trips) remaining |= all[t].takes;
  std::vector<std::size_t> order;
  while (!trips.empty()) {
    const auto ready = std::find_if(trips.begin(), trips.end(), [&](std::size_t t) {
      return canGo(all[t].takes, all[t].blocked_by, all[t].needs, remaining);
    });
    if (ready == trips.end()) return std::nullopt;
    order.push_back(*ready);
    remaining &= ~all[*ready].takes;
    trips.erase(ready);
  }
  return order;
}

double sumObjective(const std::vector<TripCandidate>& all, const std::vector<std::size_t>& trips,
                    PlanObjective objective) {
  double sum = 0.0;
  for (const std::size_t t : trips) sum += objectiveOf(all[t], objective);
  return sum;
}

// Greedy: the allowed trip with the least objective per stack taken, until the table is clear;
// over the undominated candidates `useful`, as the windows that improve on it.
std::vector<std::size_t> greedyTrips(const std::vector<TripCandidate>& all,
                                     const std::vector<std::size_t>& useful, StackSet full,
                                     PlanObjective objective) {
  std::vector<std::size_t> trips;
  for (StackSet mask = full; mask != 0;) {
    std::optional<std::size_t> best;
    double best_share = std::numeric_limits<double>::infinity();
    for (const std::size_t c : useful) {
      if (!canGo(all[c].takes, all[c].blocked_by, all[c].needs, mask)) continue;
      const double share = objectiveOf(all[c], objective) / stackCount(all[c].takes);
      if (share < best_share) {
        best_share = share;
        best = c;
      }
    }
    BUSBOY_CHECK(best.has_value(), "greedy planning found no allowed trip");
    trips.push_back(*best);
    mask &= ~all[*best].takes;
  }
  return trips;
}

Vec2 centroid(const TableState& state, StackSet set) {
  Vec2 sum;
  for (std::size_t k = 0; k < state.stacks().size(); ++k) {
    if (set & stackBit(k)) sum = sum + state.stack(k).bottom().centre();
  }
  return (1.0 / std::max(1, stackCount(set))) * sum;
}

// Re-solves windows of nearby trips exactly and keeps every improvement that can still be
// ordered against the blockers.
std::vector<std::size_t> improveByWindows(const TableState& state,
                                          const std::vector<TripCandidate>& all,
                                          const std::vector<std::size_t>& useful,
                                          std::vector<std::size_t> trips,
                                          const PlannerOptions& options) {
  // A window's best is the same whenever it comes up again, in this pass or a later one (the
  // candidates do not change); only what it is compared with does.
  std::unordered_map<StackSet, std::pair<std::vector<std::size_t>, double>> solved;
  for (int pass = 0; pass < options.improvement_passes; ++pass) {
    bool improved = false;
    const std::vector<std::size_t> seeds = trips;
    for (const std::size_t seed : seeds) {
      if (std::find(trips.begin(), trips.end(), seed) == trips.end()) continue;
      const Vec2 centre = centroid(state, all[seed].takes);
      std::vector<std::size_t> others;
      for (const std::size_t t : trips) {
        if (t != seed) others.push_back(t);
      }
      std::stable_sort(others.begin(), others.end(), [&](std::size_t a, std::size_t b) {
        return distance(centroid(state, all[a].takes), centre) <
               distance(centroid(state, all[b].takes), centre);
      });
      StackSet window = all[seed].takes;
      std::vector<std::size_t> members{seed};
      for (const std::size_t t : others) {
        if (stackCount(window | all[t].takes) > options.window_stacks) continue;
        window |= all[t].takes;
        members.push_back(t);
      }
      auto known = solved.find(window);
      if (known == solved.end())
        known = solved.emplace(window, SubsetSolver(all, useful, window, options.objective).solve())
                    .first;
      const auto& [solution, value] = known->second;
      if (!(value < sumObjective(all, members, options.objective) - 1e-9)) continue;
      std::vector<std::size_t> next;
      for (const std::size_t t : trips) {
        if (std::find(members.begin(), members.end(), t) == members.end()) next.push_back(t);
      }
      next.insert(next.end(), solution.begin(), solution.end());
      if (auto ordered = executionOrder(all, next)) {
        trips = std::move(*ordered);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return trips;
}

// Every stack (and top part) of `full` pays at least the cheapest share of a candidate that
// takes it.
double shareBound(const std::vector<TripCandidate>& all, StackSet full) {
  double bound = 0.0;
  for (StackSet rest = full; rest != 0; rest &= rest - 1) {
    const std::size_t k = static_cast<std::size_t>(std::countr_zero(rest));
    double cheapest = std::numeric_limits<double>::infinity();
    for (const TripCandidate& c : all) {
      if (c.takes & stackBit(k))
        cheapest = std::min(cheapest, c.expected_seconds / stackCount(c.takes));
    }
    bound += cheapest;
  }
  return bound;
}

}  // namespace

double Plan::gapToBound() const {
  if (exact || lower_bound_seconds <= 0.0) return 0.0;
  return expected_seconds / lower_bound_seconds - 1.0;
}

Plan planFromCandidates(const TableState& state, const std::vector<TripCandidate>& candidates,
                        const PlannerOptions& options) {
  if (options.exact_stack_limit < 0 || options.exact_stack_limit > kMaxExactStacks ||
      options.window_stacks < 1 || options.window_stacks > kMaxExactStacks ||
      options.improvement_passes < 0) {
    throw std::invalid_argument(
        "planner options: exact_stack_limit must be 0 to " + std::to_string(kMaxExactStacks) +
        ", window_stacks 1 to " + std::to_string(kMaxExactStacks) +
        " and improvement_passes not negative (got " + std::to_string(options.exact_stack_limit) +
        ", " + std::to_string(options.window_stacks) + ", " +
        std::to_string(options.improvement_passes) + ")");
  }
  const std::size_t n = state.stacks().size();
  Plan plan;
  // The stacks, and the top parts of those the candidates split (CandidateOptions::part_grasps).
  StackSet full = allStacks(n);
  for (const TripCandidate& c : candidates) full |= c.takes;
  std::vector<double> objectives;
  objectives.reserve(candidates.size());
  for (const TripCandidate& c : candidates) objectives.push_back(objectiveOf(c, options.objective));
  const std::vector<std::size_t> useful = undominatedTrips(candidates, objectives);
  std::vector<std::size_t> order;
  if (static_cast<int>(n) <= options.exact_stack_limit) {
    order = SubsetSolver(candidates, useful, full, options.objective).solve().first;
    plan.exact = true;
    plan.method = "exact";
  } else {
    // Its greedy trips and windows count stacks, and a split stack's top part would count as one.
    if (full != allStacks(n)) {
      throw std::invalid_argument(
          "the anytime search plans whole stacks only, but the candidates split some into top "
          "and rest (CandidateOptions::part_grasps, which candidatesFor turns off beyond " +
          std::to_string(options.exact_stack_limit) + " stacks; the table has " +
          std::to_string(n) + ")");
    }
    std::vector<std::size_t> trips = greedyTrips(candidates, useful, full, options.objective);
    trips = improveByWindows(state, candidates, useful, std::move(trips), options);
    const auto ordered = executionOrder(candidates, trips);
    BUSBOY_CHECK(ordered.has_value(), "the anytime plan lost its execution order");
    order = *ordered;
    plan.method = "anytime";
  }
  TableState at = state;  // each step's outcome as planned, for what the next one takes
  for (const std::size_t c : order) {
    const TripCandidate& trip = candidates[c];
    for (std::size_t a = 0; a < trip.actions.size(); ++a) {
      std::vector<std::string> binned = whatTheGraspTakes(at, trip.actions[a]).lifted;
      plan.steps.push_back(PlanStep{trip.actions[a], trip.estimates[a], std::move(binned)});
      at = applyNominal(at, trip.actions[a]);
    }
    plan.expected_seconds += trip.expected_seconds;
    plan.items += trip.items;
    plan.trips += trip.trips;
  }
  const bool proven = plan.exact && options.objective == PlanObjective::ExpectedTime;
  plan.lower_bound_seconds = proven ? plan.expected_seconds : shareBound(candidates, full);
  return plan;
}

CandidateOptions candidatesFor(const TableState& state, const PlannerOptions& options) {
  CandidateOptions candidates = options.candidates;
  if (static_cast<int>(state.stacks().size()) > options.exact_stack_limit) {
    candidates.chain_partners = 0;
    candidates.interleave = false;
    candidates.part_grasps = false;
    candidates.far_stacks = false;
    candidates.far_pulls = false;
  }
  return candidates;
}

Plan planClearing(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                  const PlannerOptions& options) {
  if (state.empty()) return Plan{{}, 0.0, 0, 0, 0.0, true, "exact"};
  CandidateOptions candidates = candidatesFor(state, options);
  candidates.least_time_only = options.objective == PlanObjective::ExpectedTime;
  return planFromCandidates(state, tripCandidates(state, model, cost, candidates), options);
}

CandidateOptions optimumCandidates(const TableState& state, const PlannerOptions& options) {
  // The widest on a table the exact search solves: a dear bare stack can still pay for the least
  // time, and the fewest trips are not decided by time at all. Larger tables get an anytime plan
  // with a bound either way, over the options' candidates.
  CandidateOptions candidates = options.candidates;
  candidates.least_time_only = true;
  candidates.count_trips_too = true;
  if (static_cast<int>(state.stacks().size()) <= options.exact_stack_limit) {
    candidates.build_only_when_cheaper = false;
    candidates.chain_only_when_cheaper = false;
    candidates.chain_pulls = true;
    candidates.stacks_beside_pull = true;
    candidates.far_pulls = true;
    candidates.far_chain_stacks = true;
    candidates.build_partners = static_cast<int>(kMaxPlannedStacks);
  } else {
    candidates.chain_partners = 0;
    candidates.interleave = false;
    candidates.part_grasps = false;
    candidates.far_stacks = false;
    candidates.far_pulls = false;
  }
  return candidates;
}

Optimum findOptimum(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                    const PlannerOptions& options) {
  if (state.empty())
    return Optimum{planClearing(state, model, cost, options),
                   planClearing(state, model, cost, options)};
  const CandidateOptions candidates = optimumCandidates(state, options);
  const std::vector<TripCandidate> all = tripCandidates(state, model, cost, candidates);
  PlannerOptions fastest = options;
  fastest.objective = PlanObjective::ExpectedTime;
  PlannerOptions fewest = options;
  fewest.objective = PlanObjective::FewestTrips;
  return Optimum{planFromCandidates(state, all, fastest), planFromCandidates(state, all, fewest)};
}

}  // namespace busboy
