#include "planning/trip_candidates.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning/trip_builder.h"

namespace busboy {
namespace trip_builder {
namespace {

double rimAngle(int index, int count) { return 2.0 * std::numbers::pi * index / count; }

}  // namespace

CandidateBuilder::CandidateBuilder(const TableState& state, const PlanningModel& model,
                                   const ActionCost& cost, const CandidateOptions& options)
    : state_(state),
      model_(model),
      cost_(cost),
      options_(options),
      n_(state.stacks().size()),
      best_angle_(n_, 0.0),
      single_seconds_(n_, 0.0),
      whole_(n_, false),
      ranked_(n_) {}

CandidateBuilder::CandidateBuilder(const TableState& state, const ChainStart& chain,
                                   const CandidateOptions& options)
    : CandidateBuilder(state, chain.parent->model_, chain.parent->cost_, options) {
  if (chain.as_observed.size() != n_ || chain.unit == 0)
    throw std::logic_error("a chained trip's builder needs its unit and a parent stack for each");
  chain_ = &chain;
}

std::vector<TripCandidate> CandidateBuilder::build() {
  for (std::size_t k = 0; k < n_; ++k) addSingles(k);
  const auto near = neighbours();
  const auto& second = chain_ != nullptr ? chain_->second_stack : std::nullopt;
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = 0; j < n_; ++j) {
      if (i == j || !whole_[i] || !whole_[j] || !(near[i][j] || near[j][i])) continue;
      if (second && (i != second->first || j != second->second) && !besidePulled(i, j)) continue;
      // After a chain's bare stack, trips of one action are trips of two the parent has: only
      // their bare first parts are kept, to start trips of two.
      const bool grasps = chain_ == nullptr;
      if (i < j && grasps) addMulti(i, j);
      if (!second) addPullGrasp(i, j, grasps);
      addStackGrasps(i, j, near[j], grasps);
    }
  }
  if (options_.least_time_only) makeSplits();
  std::vector<std::optional<ActionEstimate>> costs;
  costs.reserve(bare_starts_.size());
  for (std::size_t s = 0; s < bare_starts_.size(); ++s) {
    const BareStart& start = bare_starts_[s];
    costs.push_back(estimate(start.first, state_));
    if (!costs.back()) continue;
    const StartedBy started(*this, s);
    if (const auto* pull = std::get_if<Pull>(&start.first)) {
      addBuiltPulls(start.i, start.j, *pull, *costs.back(), start.blocked);
    } else {
      addBuiltStacks(start.i, start.j, std::get<StackMove>(start.first), *costs.back(),
                     start.blocked);
    }
  }
  // After every trip of two actions, so that alreadyBetter knows them all; with
  // least_time_only, so do the splits (the same rule undominatedTrips applies to all of them).
  if (options_.least_time_only && options_.chain_partners > 0) makeSplits();
  for (std::size_t s = 0; s < bare_starts_.size() && options_.chain_partners > 0; ++s) {
    const BareStart& start = bare_starts_[s];
    const bool pull = std::holds_alternative<Pull>(start.first);
    // With chain_only_when_cheaper, a bare stack that costs at least a single trip of what it
    // moves starts a chain only where it opens a multi-object grasp window: where the rest of
    // the chain could go as well with j as it was, i's own trip and that rest cost no more.
    if (!costs[s] || (pull && !options_.chain_pulls && !pullOpensGraspWindow(start)) ||
        (!pull && options_.chain_only_when_cheaper &&
         !(costs[s]->expected_seconds < single_seconds_[start.i]) &&
         !opensGraspWindow(start.i, start.j)))
      continue;
    const StartedBy started(*this, s);
    addChains(start.i, start.j, start.first, *costs[s], start.blocked);
  }
  if (options_.interleave && chain_ == nullptr) addInterleaved(costs);
  return std::move(out_);
}

bool CandidateBuilder::pullOpensGraspWindow(const BareStart& start) const {
  const Vec2 displacement = std::get<Pull>(start.first).displacement;
  const double height = wholeHeight(state_.stack(start.i), model_);
  const std::vector<std::size_t> near =
      partners(start.j, {start.i, start.j}, options_.chain_partners);
  for (const std::size_t m : near) {
    // Where m alone is within the window already, the chain opens none: a restriction for the
    // time of a decision, as chain_only_when_cheaper's (findOptimum makes every chain).
    if (withinHeightWindow(wholeHeight(state_.stack(m), model_), height, model_) ||
        !reachesPulled(start.i, displacement, m))
      continue;
    for (const std::size_t k : near) {
      if (k == m || !mayStandOn(state_.stack(k).bottom(), state_.stack(m).top(), model_)) continue;
      const Stack km = stackedResult(state_.stack(k), 0, state_.stack(m));
      if (withinHeightWindow(wholeHeight(km, model_), height, model_)) return true;
      for (const std::size_t l : near) {
        if (l == k || l == m || !mayStandOn(state_.stack(l).bottom(), km.top(), model_)) continue;
        if (withinHeightWindow(wholeHeight(stackedResult(state_.stack(l), 0, km), model_), height,
                               model_))
          return true;
      }
    }
  }
  return false;
}

bool CandidateBuilder::besidePulled(std::size_t i, std::size_t j) const {
  const std::size_t pulled = static_cast<std::size_t>(std::countr_zero(chain_->unit));
  return i != pulled && j != pulled && reachesPulled(pulled, {0.0, 0.0}, j);
}

bool CandidateBuilder::reachesPulled(std::size_t i, Vec2 displacement, std::size_t m) const {
  return withinJawReach(unitCentre(state_, {i, 0}) + displacement,
                        unitGraspRadius(state_, {i, 0}, model_), unitCentre(state_, {m, 0}),
                        unitGraspRadius(state_, {m, 0}, model_), model_);
}

bool CandidateBuilder::opensGraspWindow(std::size_t i, std::size_t j) const {
  const Stack built = stackedResult(state_, unit(i), j);
  const double before = wholeHeight(state_.stack(j), model_);
  const double after = wholeHeight(built, model_);
  if (std::abs(after - before) <= 1e-9) return false;
  const auto opens = [&](double partner) {
    return withinHeightWindow(after, partner, model_) &&
           !withinHeightWindow(before, partner, model_);
  };
  const std::vector<std::size_t> near = partners(j, {i, j}, options_.chain_partners);
  std::vector<double> heights;  // of each of `near`, as it stands
  heights.reserve(near.size());
  for (const std::size_t k : near) heights.push_back(wholeHeight(state_.stack(k), model_));
  for (std::size_t a = 0; a < near.size(); ++a) {
    const std::size_t k = near[a];
    if (opens(heights[a])) return true;
    for (const std::size_t m : partners(k, {i, j, k}, options_.build_partners)) {
      if (opens(wholeHeight(stackedResult(state_, unit(m), k), model_))) return true;
    }
  }
  // Or the unit stacked onto one of them, k, and grasped with another, l: the unit on k within
  // l's window, and j alone on k not (a fork stacked onto a fork, the two onto a third, and the
  // three grasped with a bowl).
  for (std::size_t a = 0; a < near.size(); ++a) {
    const std::size_t k = near[a];
    const double on_k = wholeHeight(stackedResult(built, 0, state_.stack(k)), model_);
    const double j_on_k = wholeHeight(stackedResult(state_, unit(j), k), model_);
    for (std::size_t b = 0; b < near.size(); ++b) {
      if (b != a && withinHeightWindow(on_k, heights[b], model_) &&
          !withinHeightWindow(j_on_k, heights[b], model_))
        return true;
    }
  }
  return false;
}

ItemLocation CandidateBuilder::unit(std::size_t k) const {
  return {k, lowestGraspableLevel(state_.stack(k), model_.cell.tableware, model_.cell.gripper)};
}

std::optional<ActionEstimate> CandidateBuilder::estimate(const Action& action,
                                                         const TableState& before) const {
  Result<ActionEstimate> e = cost_.estimate(action, before);
  if (!e) return std::nullopt;
  return checked(action, *e);
}

std::optional<ActionEstimate> CandidateBuilder::estimate(
    const Action& action, const TableState& before,
    const std::function<bool(double least)>& too_dear) const {
  const std::optional<ActionEstimate> e = cost_.estimateUnless(action, before, too_dear);
  if (!e) return std::nullopt;
  return checked(action, *e);
}

ActionEstimate CandidateBuilder::checked(const Action& action, const ActionEstimate& e) const {
  const double least = cost_.leastSeconds(kindOf(action));
  if (e.expected_seconds < least - 1e-9) {
    throw std::logic_error("the \"" + std::string(cost_.name()) + "\" cost estimated " +
                           describe(action) + " at " + std::to_string(e.expected_seconds) +
                           " s, below its own least " + std::to_string(least) + " s");
  }
  return e;
}

bool CandidateBuilder::useless(StackSet takes, double seconds, StackSet blocked, StackSet needs) {
  if (alreadyBetter(takes, seconds, blocked, needs)) return true;
  if (free_splits_ && !(seconds < free_splits_->split(takes)) &&
      (!options_.count_trips_too || alreadyTaken(takes, blocked, needs)))
    return true;
  if (chain_ == nullptr) return false;
  const StackSet chain_takes = chain_->asObserved(takes) | chain_->moved;
  return chain_->parent->useless(chain_takes, chain_->seconds + seconds,
                                 chain_->blocked | chain_->asObserved(blocked),
                                 (chain_->asObserved(needs) | chain_->needs) & ~chain_takes);
}

// A trip of one action from the observed state.
std::optional<TripCandidate> CandidateBuilder::evaluate(Action action, StackSet takes,
                                                        StackSet blocked_by) const {
  const auto e = estimate(action, state_);
  if (!e) return std::nullopt;
  const int items = static_cast<int>(whatTheGraspTakes(state_, action).lifted.size());
  return TripCandidate{{std::move(action)}, {*e}, e->expected_seconds, takes, blocked_by, items};
}

// The cheapest of several ways (rim angles) of one trip, as one candidate.
std::optional<TripCandidate> CandidateBuilder::cheapest(std::vector<Action> ways, StackSet takes,
                                                        StackSet blocked_by) const {
  std::optional<TripCandidate> best;
  for (Action& a : ways) {
    auto c = evaluate(std::move(a), takes, blocked_by);
    if (c && (!best || c->expected_seconds < best->expected_seconds)) best = std::move(c);
  }
  return best;
}

void CandidateBuilder::add(std::optional<TripCandidate> candidate) {
  // A trip that waits for a stack it takes can never go (a pull whose corridor the stack it
  // later stacks lies in); nor can a pair of trips made of it (interleaved_trips.cpp), whose
  // waits leave out the stacks the pair takes.
  if (!candidate || (candidate->blocked_by & candidate->takes) != 0) return;
  by_takes_.emplace(candidate->takes, {}).first->push_back(out_.size());
  if (starting_ != kNoStart) by_start_[starting_].push_back(out_.size());
  out_.push_back(std::move(*candidate));
}

void CandidateBuilder::makeSplits() {
  std::vector<double> seconds;
  seconds.reserve(out_.size());
  for (const TripCandidate& c : out_) seconds.push_back(c.expected_seconds);
  free_splits_.emplace(out_, seconds);
}

bool CandidateBuilder::alreadyBetter(StackSet takes, double seconds, StackSet blocked,
                                     StackSet needs) const {
  const std::vector<std::size_t>* same = by_takes_.find(takes);
  if (same == nullptr) return false;
  return std::any_of(same->begin(), same->end(), [&](std::size_t c) {
    return out_[c].expected_seconds <= seconds && (out_[c].blocked_by & ~blocked) == 0 &&
           (out_[c].needs & ~needs) == 0;
  });
}

bool CandidateBuilder::alreadyTaken(StackSet takes, StackSet blocked, StackSet needs) const {
  return alreadyBetter(takes, std::numeric_limits<double>::infinity(), blocked, needs);
}

// Every rim angle for a dish (the arm's motion differs by up to 3 s between them); the best
// one is kept as the stack's angle for the grasps and picks of combined trips.
void CandidateBuilder::addSingles(std::size_t k) {
  const ItemLocation u = unit(k);
  whole_[k] = u.level == 0;
  if (chain_ != nullptr) {
    const std::size_t o = chain_->as_observed.at(k);
    best_angle_[k] = chain_->parent->best_angle_[o];
    single_seconds_[k] = chain_->parent->single_seconds_[o];
    return;
  }
  const bool dish = isDish(state_.item(u).kind);
  const int angles = dish ? std::max(1, options_.rim_angles) : 1;
  std::vector<Action> ways;
  ways.reserve(static_cast<std::size_t>(angles));
  for (int a = 0; a < angles; ++a)
    ways.push_back(makeSingleGrasp(state_, u, rimAngle(a, angles), model_));
  std::optional<TripCandidate> best = cheapest(std::move(ways), stackBit(k), 0);
  if (!best) {
    throw std::runtime_error("the cell cannot grasp \"" + state_.item(u).id +
                             "\" at any rim point");
  }
  const Vec2 at =
      planar(std::get<Grasp>(best->actions.front()).pose.point) - state_.item(u).centre();
  best_angle_[k] = dish ? std::atan2(at.y, at.x) : 0.0;
  single_seconds_[k] = best->expected_seconds;
  // A stack that is not whole-graspable leaves its lower part behind: still a trip.
  out_.push_back(std::move(*best));
}

// near[i][j]: j is among the pair_neighbours stacks nearest to i.
std::vector<std::vector<bool>> CandidateBuilder::neighbours() {
  std::vector<std::vector<bool>> near(n_, std::vector<bool>(n_, false));
  const std::size_t keep = static_cast<std::size_t>(std::max(0, options_.pair_neighbours));
  for (std::size_t i = 0; i < n_; ++i) {
    std::vector<std::size_t> others;
    for (std::size_t j = 0; j < n_; ++j) {
      if (j != i) others.push_back(j);
    }
    const Vec2 c = state_.stack(i).bottom().centre();
    std::stable_sort(others.begin(), others.end(), [&](std::size_t a, std::size_t b) {
      return distance(c, state_.stack(a).bottom().centre()) <
             distance(c, state_.stack(b).bottom().centre());
    });
    for (std::size_t r = 0; r < std::min(keep, others.size()); ++r) near[i][others[r]] = true;
    ranked_[i] = std::move(others);
  }
  return near;
}

TableState CandidateBuilder::only(const std::vector<std::size_t>& keep) const {
  std::vector<Stack> stacks;
  stacks.reserve(keep.size());
  for (const std::size_t k : keep) stacks.push_back(state_.stack(k));
  return TableState(state_, std::move(stacks));
}

// The stacks that make a rule refuse what it allows for stacks a and b alone (indices 0 and 1
// of the state it is given, as only() keeps the order it is given). The rules check other items one
// by one (corridor, footprint), so each blocker is found on its own.
template <typename Rule>
StackSet CandidateBuilder::blockers(std::size_t a, std::size_t b,
                                    const Rule& allowed_alone_with) const {
  StackSet set = 0;
  const Vec2 ca = state_.stack(a).bottom().centre();
  const Vec2 cb = state_.stack(b).bottom().centre();
  for (std::size_t k = 0; k < n_; ++k) {
    if (k == a || k == b) continue;
    if (distanceToSegment(state_.stack(k).bottom().centre(), ca, cb) > kBlockerReach) continue;
    if (!allowed_alone_with(only({a, b, k}))) set |= stackBit(k);
  }
  return set;
}

void CandidateBuilder::addMulti(std::size_t i, std::size_t j) {
  if (!withinHeightWindow(unitGraspHeight(state_, unit(i), model_),
                          unitGraspHeight(state_, unit(j), model_), model_) ||
      !checkMultiGrasp(state_, unit(i), unit(j), model_))
    return;
  add(evaluate(Action{makeMultiGrasp(state_, unit(i), unit(j), model_)}, stackBit(i) | stackBit(j),
               0));
}

void CandidateBuilder::addPullGrasp(std::size_t i, std::size_t j, bool grasps) {
  const auto plan = [&](const TableState& s) { return planPull(s, 0, 1, model_); };
  if (!withinHeightWindow(wholeHeight(state_.stack(i), model_),
                          wholeHeight(state_.stack(j), model_), model_))
    return;  // refused with or without any other stack
  Result<Pull> pull = planPull(state_, i, j, model_);
  StackSet blocked = 0;
  if (!pull) {
    pull = plan(only({i, j}));
    if (!pull) return;
    blocked = blockers(i, j, [&](const TableState& s) { return static_cast<bool>(plan(s)); });
    if (blocked == 0) return;  // refused for a reason no removal changes
  }
  if (options_.build_stacks) bare_starts_.push_back({i, j, Action{*pull.value}, blocked});
  if (!grasps) return;
  const TableState after = applyNominal(state_, Action{*pull.value});
  Grasp grasp = makeMultiGrasp(after, requireLocation(after, pull.value->moved),
                               requireLocation(after, pull.value->toward), model_);
  add(evaluate(Action{PullGrasp{std::move(*pull.value), std::move(grasp)}},
               stackBit(i) | stackBit(j), blocked));
}

// i onto j, then a grasp of the result alone, and with each neighbour of j it can take along.
// The pick is at i's best rim angle and the grasp at j's: trying j's angle for the pick too
// (the wrist turns less between place and grasp) saved 0.1% of the time on Tier 1 for twice
// the planning time.
void CandidateBuilder::addStackGrasps(std::size_t i, std::size_t j, const std::vector<bool>& near_j,
                                      bool grasps) {
  const auto plan = [&](const TableState& s) {
    return planStack(s, {0, 0}, 1, best_angle_[i], model_);
  };
  Result<StackMove> move = planStack(state_, unit(i), j, best_angle_[i], model_);
  StackSet blocked = 0;
  if (!move) {
    move = plan(only({i, j}));
    if (!move) return;
    blocked = blockers(i, j, [&](const TableState& s) { return static_cast<bool>(plan(s)); });
    if (blocked == 0) return;
  }
  if (options_.build_stacks) bare_starts_.push_back({i, j, Action{*move.value}, blocked});
  if (!grasps) return;
  const StackSet takes = stackBit(i) | stackBit(j);
  const TableState after = applyNominal(state_, Action{*move.value});
  const ItemLocation result{requireLocation(after, move.value->moved).stack, 0};
  add(evaluate(
      Action{StackGrasp{*move.value, makeSingleGrasp(after, result, best_angle_[j], model_)}},
      takes, blocked));
  const double result_height = unitGraspHeight(after, result, model_);
  for (std::size_t k = 0; k < n_; ++k) {
    if (k == i || k == j || !near_j[k] || !whole_[k]) continue;
    if (!withinHeightWindow(result_height, wholeHeight(state_.stack(k), model_), model_)) continue;
    const ItemLocation other = requireLocation(after, state_.stack(k).bottom().id);
    if (!checkMultiGrasp(after, result, other, model_)) continue;
    add(evaluate(Action{StackGrasp{*move.value, makeMultiGrasp(after, result, other, model_)}},
                 takes | stackBit(k), blocked));
  }
}

}  // namespace trip_builder

std::vector<TripCandidate> tripCandidates(const TableState& state, const PlanningModel& model,
                                          const ActionCost& cost, const CandidateOptions& options) {
  if (state.stacks().size() > kMaxPlannedStacks) {
    throw std::invalid_argument("the planner handles at most " + std::to_string(kMaxPlannedStacks) +
                                " stacks, the table has " + std::to_string(state.stacks().size()));
  }
  return trip_builder::CandidateBuilder(state, model, cost, options).build();
}

}  // namespace busboy
