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
                                   const ActionCost& cost, const CandidateOptions& options,
                                   const StackParts* parts, StackSet focus)
    : state_(state),
      model_(model),
      cost_(cost),
      options_(options),
      parts_(parts != nullptr && parts->any() ? parts : nullptr),
      focus_(focus),
      n_(state.stacks().size()),
      best_angle_(n_, 0.0),
      single_seconds_(n_, 0.0),
      top_angle_(n_, 0.0),
      whole_(n_, false),
      ranked_(n_) {
  if (parts_ != nullptr && (parts_->level.size() != n_ || parts_->top.size() != n_))
    throw std::logic_error("the candidate builder's split of the stacks is not of its table");
}

CandidateBuilder::CandidateBuilder(const TableState& state, const ChainStart& chain,
                                   const CandidateOptions& options)
    : CandidateBuilder(state, chain.parent->model_, chain.parent->cost_, options) {
  if (chain.as_observed.size() != n_ || chain.unit == 0)
    throw std::logic_error("a chained trip's builder needs its unit and a parent stack for each");
  chain_ = &chain;
}

std::vector<TripCandidate> CandidateBuilder::build() {
  for (std::size_t k = 0; k < n_; ++k) addSingles(k);
  for (std::size_t k = 0; k < n_; ++k) {
    if (split(k)) addTopSingle(k);
  }
  const auto near = neighbours();
  const auto& second = chain_ != nullptr ? chain_->second_stack : std::nullopt;
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = 0; j < n_; ++j) {
      if (i == j || !whole_[i] || !whole_[j] || !(near[i][j] || near[j][i])) continue;
      if (second && (i != second->first || j != second->second) && !besidePulled(i, j)) continue;
      if (chain_ != nullptr &&
          (chain_->far_only || ((stackBit(i) | stackBit(j)) & chain_->far) != 0)) {
        const auto& pulls = chain_->far_pulls;
        if (std::find(pulls.begin(), pulls.end(), std::pair{i, j}) != pulls.end())
          addPullGrasp(i, j, false);
        const auto& stacks = chain_->far_stacks;
        if (std::find(stacks.begin(), stacks.end(), std::pair{i, j}) != stacks.end())
          addStackGrasps(i, j, near[j], false);
        continue;
      }
      // After a chain's bare stack, trips of one action are trips of two the parent has: only
      // their bare first parts are kept, to start trips of two.
      const bool grasps = chain_ == nullptr;
      if (i < j && grasps) addMulti(i, j);
      if (!second) addPullGrasp(i, j, grasps);
      addStackGrasps(i, j, near[j], grasps);
    }
  }
  for (std::size_t k = 0; k < n_; ++k) {
    if (split(k)) addTopPairs(k);
  }
  if (options_.least_time_only) makeSplits();
  std::vector<std::optional<ActionEstimate>> costs;
  costs.reserve(bare_starts_.size());
  for (std::size_t s = 0; s < bare_starts_.size(); ++s) {
    const BareStart& start = bare_starts_[s];
    costs.push_back(estimate(start.first, state_));
    if (!costs.back()) continue;
    const StartedBy started(*this, s);
    addBuiltTrips(start, *costs.back());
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
    if (!costs[s] || (pull && !options_.chain_pulls && !pullOpensGraspWindow(start))) continue;
    if (!pull && options_.chain_only_when_cheaper &&
        !(costs[s]->expected_seconds < single_seconds_[start.i]) &&
        !opensGraspWindow(start.i, start.j))
      continue;
    const std::vector<std::size_t> nearest =
        partners(start.j, {start.i, start.j}, options_.chain_partners);
    FarStarts far;
    if (!pull && options_.far_pulls) far.pulls = farPulls(start, *costs[s], nearest, costs);
    if (!pull && options_.far_chain_stacks)
      far.stacks = farStacks(start, *costs[s], nearest, costs);
    const StartedBy started(*this, s);
    addChains(start.i, start.j, start.first, *costs[s], start.blocked, nearest, far);
  }
  if (options_.interleave && chain_ == nullptr) addInterleaved(costs);
  return std::move(out_);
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
  if (pair_ends_ != nullptr) return !endCouldPay(takes, seconds, blocked, needs);
  return uselessAlone(takes, seconds, blocked, needs);
}

bool CandidateBuilder::uselessAlone(StackSet takes, double seconds, StackSet blocked,
                                    StackSet needs) {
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
  if (pair_ends_ != nullptr) {
    addPairEnd(std::move(*candidate));
    return;
  }
  by_takes_.emplace(candidate->takes, {}).first->push_back(out_.size());
  if (starting_ != kNoStart) by_start_[starting_].push_back(out_.size());
  out_.push_back(std::move(*candidate));
}

void CandidateBuilder::makeSplits() {
  std::vector<double> seconds;
  seconds.reserve(out_.size());
  for (const TripCandidate& c : out_) seconds.push_back(c.expected_seconds);
  free_splits_.emplace(out_, seconds);
  for (const auto& [takes, trip_seconds] : split_seeds_) free_splits_->addTrip(takes, trip_seconds);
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
  // A rest's builder: the stacks but the rest are the observed table's, grasped the same way.
  if (singles_from_ != nullptr && k != singles_except_) {
    best_angle_[k] = singles_from_->best_angle_[k];
    single_seconds_[k] = singles_from_->single_seconds_[k];
    out_.push_back(singles_from_->singles_[k]);
    return;
  }
  std::optional<TripCandidate> best = bestSingle(u, stackBit(k), best_angle_[k]);
  if (!best) {
    throw std::runtime_error("the cell cannot grasp \"" + state_.item(u).id +
                             "\" at any rim point");
  }
  single_seconds_[k] = best->expected_seconds;
  if (parts_ != nullptr) singles_.push_back(*best);  // for the rests' builders
  // A stack that is not whole-graspable leaves its lower part behind: still a trip.
  out_.push_back(std::move(*best));
}

std::optional<TripCandidate> CandidateBuilder::bestSingle(ItemLocation u, StackSet takes,
                                                          double& angle) const {
  const bool dish = isDish(state_.item(u).kind);
  const int angles = dish ? std::max(1, options_.rim_angles) : 1;
  std::vector<Action> ways;
  ways.reserve(static_cast<std::size_t>(angles));
  for (int a = 0; a < angles; ++a)
    ways.push_back(makeSingleGrasp(state_, u, rimAngle(a, angles), model_));
  std::optional<TripCandidate> best = cheapest(std::move(ways), takes, 0);
  if (!best) return best;
  const Vec2 at =
      planar(std::get<Grasp>(best->actions.front()).pose.point) - state_.item(u).centre();
  angle = dish ? std::atan2(at.y, at.x) : 0.0;
  return best;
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
  if (!focused(stackBit(i) | stackBit(j))) return;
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
  if (!grasps || !focused(stackBit(i) | stackBit(j))) return;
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
  const auto planned = stackWithBlockers(unit(i), j, best_angle_[i]);
  if (!planned) return;
  const auto& [move, blocked] = *planned;
  if (options_.build_stacks) bare_starts_.push_back({i, j, Action{move}, blocked});
  if (!grasps) return;
  const StackSet takes = stackBit(i) | stackBit(j);
  // With a focus that is neither i nor j, only a partner that is one can serve.
  const bool own = focused(takes);
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k < n_; ++k) {
    if (k != i && k != j && near_j[k] && (own || focused(stackBit(k)))) near.push_back(k);
  }
  if (!own && near.empty()) return;
  const TableState after = applyNominal(state_, Action{move});
  const ItemLocation result{requireLocation(after, move.moved).stack, 0};
  addGraspsAfter(move, after, result, best_angle_[j], takes, blocked,
                 graspPartners(after, result, near, parts_ != nullptr), own);
  if (!split(j)) return;
  // The result grasped from j's top part up too, leaving j's rest (part_trips.cpp).
  const ItemLocation from_top{result.stack, parts_->level[j]};
  if (checkGraspUnit(after, from_top, model_))
    addGraspsAfter(move, after, from_top, top_angle_[j], stackBit(i) | parts_->top[j], blocked,
                   graspPartners(after, from_top, near, false));
}

void CandidateBuilder::addGraspsAfter(
    const StackMove& move, const TableState& after, ItemLocation result, double angle,
    StackSet takes, StackSet blocked,
    const std::vector<std::pair<ItemLocation, StackSet>>& partners, bool alone) {
  if (alone) {
    add(evaluate(Action{StackGrasp{move, makeSingleGrasp(after, result, angle, model_)}}, takes,
                 blocked));
  }
  for (const auto& [other, bits] : partners) {
    add(evaluate(Action{StackGrasp{move, makeMultiGrasp(after, result, other, model_)}},
                 takes | bits, blocked));
  }
}

std::optional<std::pair<StackMove, StackSet>> CandidateBuilder::stackWithBlockers(
    ItemLocation moved, std::size_t onto, double angle) const {
  Result<StackMove> move = planStack(state_, moved, onto, angle, model_);
  if (move) return std::pair{std::move(*move.value), StackSet{0}};
  const auto plan = [&](const TableState& s) {
    return planStack(s, {0, moved.level}, 1, angle, model_);
  };
  move = plan(only({moved.stack, onto}));
  if (!move) return std::nullopt;
  const StackSet blocked =
      blockers(moved.stack, onto, [&](const TableState& s) { return static_cast<bool>(plan(s)); });
  if (blocked == 0) return std::nullopt;  // refused for a reason no removal changes
  return std::pair{std::move(*move.value), blocked};
}

std::vector<std::pair<ItemLocation, StackSet>> CandidateBuilder::graspPartners(
    const TableState& after, ItemLocation result, const std::vector<std::size_t>& near, bool tops,
    std::size_t rest_of) const {
  std::vector<std::pair<ItemLocation, StackSet>> out;
  const double result_height = unitGraspHeight(after, result, model_);
  const auto fits = [&](double height) {
    return withinHeightWindow(result_height, height, model_);
  };
  for (const std::size_t k : near) {
    if (!whole_[k]) continue;
    // The heights are the observed stack's, but for the rest of one that lost its top part.
    const Stack& observed = state_.stack(k);
    const bool whole_fits = k == rest_of || fits(wholeHeight(observed, model_));
    const bool top_fits =
        tops && split(k) &&
        fits(graspHeight(observed, parts_->level[k], model_.cell.tableware, model_.cell.gripper));
    if (!whole_fits && !top_fits) continue;
    const std::size_t at = requireLocation(after, bottomId(k)).stack;
    const ItemLocation whole{at, 0};
    if (whole_fits && (k != rest_of || fits(unitGraspHeight(after, whole, model_))) &&
        checkMultiGrasp(after, result, whole, model_))
      out.emplace_back(whole, stackBit(k));
    const ItemLocation top{at, top_fits ? parts_->level[k] : 0};
    if (top_fits && checkMultiGrasp(after, result, top, model_))
      out.emplace_back(top, parts_->top[k]);
  }
  return out;
}

}  // namespace trip_builder

std::vector<TripCandidate> tripCandidates(const TableState& state, const PlanningModel& model,
                                          const ActionCost& cost, const CandidateOptions& options) {
  if (state.stacks().size() > kMaxPlannedStacks) {
    throw std::invalid_argument("the planner handles at most " + std::to_string(kMaxPlannedStacks) +
                                " stacks, the table has " + std::to_string(state.stacks().size()));
  }
  const trip_builder::StackParts parts = trip_builder::splitStacks(state, model, options);
  trip_builder::CandidateBuilder builder(state, model, cost, options, &parts);
  std::vector<TripCandidate> all = builder.build();
  if (!parts.any()) return all;
  // A trip planned with a split stack as observed takes (or needs) the whole of it.
  for (TripCandidate& c : all) {
    c.takes = parts.whole(c.takes);
    c.needs = parts.whole(c.needs);
  }
  trip_builder::addBottomTrips(state, model, cost, options, parts, builder, all);
  return all;
}

}  // namespace busboy
