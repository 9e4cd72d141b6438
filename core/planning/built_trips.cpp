// Trips of two actions: a bare stack or a bare pull, then the grasp it prepares (see
// planning/trip_candidates.h). Every second action is made from the ids of the stacks' bottom
// items, so the same recipe serves the observed state after the first action and that state
// with the trip's own stacks alone, from which blockers are found.
#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning/trip_builder.h"

namespace busboy::trip_builder {
namespace {

ItemLocation wholeStackOf(const TableState& s, const std::string& id) {
  return {requireLocation(s, id).stack, 0};
}

// The stack of `moved` onto the stack of `onto` (picked at `pick_angle`), then a grasp of the
// result alone (at `grasp_angle`) or with the stack of `partner`.
std::optional<Action> stackThenGrasp(const TableState& s, const std::string& moved,
                                     const std::string& onto, double pick_angle, double grasp_angle,
                                     const std::string* partner, const PlanningModel& model) {
  Result<StackMove> move =
      planStack(s, wholeStackOf(s, moved), requireLocation(s, onto).stack, pick_angle, model);
  if (!move) return std::nullopt;
  const TableState after = applyNominal(s, Action{*move.value});
  const ItemLocation result = wholeStackOf(after, moved);
  if (partner == nullptr)
    return Action{StackGrasp{*move.value, makeSingleGrasp(after, result, grasp_angle, model)}};
  const ItemLocation other = wholeStackOf(after, *partner);
  if (!checkMultiGrasp(after, result, other, model)) return std::nullopt;
  return Action{StackGrasp{*move.value, makeMultiGrasp(after, result, other, model)}};
}

// A pull of the stack of `from` toward that of `to`, then the multi-object grasp of the two
// (the pull rule allows only pulls that such a grasp can follow).
std::optional<Action> pullThenGrasp(const TableState& s, const std::string& from,
                                    const std::string& to, const PlanningModel& model) {
  Result<Pull> pull =
      planPull(s, requireLocation(s, from).stack, requireLocation(s, to).stack, model);
  if (!pull) return std::nullopt;
  const TableState after = applyNominal(s, Action{*pull.value});
  Grasp grasp = makeMultiGrasp(after, wholeStackOf(after, from), wholeStackOf(after, to), model);
  return Action{PullGrasp{std::move(*pull.value), std::move(grasp)}};
}

std::optional<Action> multiGraspOf(const TableState& s, const std::string& a, const std::string& b,
                                   const PlanningModel& model) {
  const ItemLocation ua = wholeStackOf(s, a);
  const ItemLocation ub = wholeStackOf(s, b);
  if (!checkMultiGrasp(s, ua, ub, model)) return std::nullopt;
  return Action{makeMultiGrasp(s, ua, ub, model)};
}

}  // namespace

std::vector<std::size_t> CandidateBuilder::partners(std::size_t k,
                                                    std::initializer_list<std::size_t> used,
                                                    int limit) const {
  std::vector<std::size_t> out;
  for (const std::size_t p : ranked_[k]) {
    if (static_cast<int>(out.size()) >= limit) break;
    if (std::find(used.begin(), used.end(), p) != used.end() || !whole_[p] ||
        (chain_ != nullptr && (chain_->far & stackBit(p)) != 0))
      continue;
    out.push_back(p);
  }
  return out;
}

void CandidateBuilder::addBuiltTrips(const BareStart& start, const ActionEstimate& cost) {
  if (const auto* pull = std::get_if<Pull>(&start.first)) {
    addBuiltPulls(start.i, start.j, *pull, cost, start.blocked);
  } else {
    addBuiltStacks(start.i, start.j, std::get<StackMove>(start.first), cost, start.blocked);
  }
}

const TableState& CandidateBuilder::ownAfter(BuiltStart& start, StackSet takes) const {
  auto known = start.own_after.find(takes);
  if (known == start.own_after.end())
    known = start.own_after.emplace(takes, applyNominal(only(members(takes)), start.first)).first;
  return known->second;
}

void CandidateBuilder::addBuilt(BuiltStart& start, StackSet takes, ActionKind kind,
                                const FinalAction& final, bool others_can_refuse) {
  // Made with the trip's stacks alone, then checked against each other stack within reach on
  // its own: the rules refuse an action for other items one item at a time (a clearance or a
  // corridor), so it is refused with every stack there exactly when some one of them refuses
  // it, and it waits for those to be gone. That is cheaper than the whole table, and where
  // nothing refuses it the candidate is the same.
  // First with the least the final action can cost, before it is planned and costed (most
  // are left out here), then with what it costs.
  const double first_seconds = start.cost.expected_seconds;
  const StackSet needs = start.toward & ~takes;
  if (!focused(takes) ||
      useless(takes, first_seconds + cost_.leastSeconds(kind), start.blocked, needs))
    return;
  const TableState& own_after = ownAfter(start, takes);
  std::optional<Action> f = final(own_after);
  if (!f) return;
  // Then with the least this action can cost, which is quicker to know than what it costs.
  const auto e = estimate(*f, own_after, [&](double least) {
    return useless(takes, first_seconds + least, start.blocked, needs);
  });
  if (!e) return;
  const double seconds = first_seconds + e->expected_seconds;
  if (useless(takes, seconds, start.blocked, needs)) return;
  const std::vector<std::size_t> own = members(takes);
  StackSet more = 0;
  for (std::size_t k = 0; others_can_refuse && k < n_; ++k) {
    if ((takes & stackBit(k)) != 0 || !withinReach(k, own)) continue;
    std::vector<std::size_t> with = own;
    with.push_back(k);
    if (!final(applyNominal(only(with), start.first))) more |= stackBit(k);
  }
  const int items = static_cast<int>(whatTheGraspTakes(own_after, *f).lifted.size());
  add(TripCandidate{{start.first, std::move(*f)},
                    {start.cost, *e},
                    seconds,
                    takes,
                    start.blocked | more,
                    items,
                    1,
                    needs});
}

bool CandidateBuilder::withinReach(std::size_t k, const std::vector<std::size_t>& own) const {
  const Vec2 c = state_.stack(k).bottom().centre();
  for (std::size_t a = 0; a < own.size(); ++a) {
    for (std::size_t b = a; b < own.size(); ++b) {
      if (distanceToSegment(c, state_.stack(own[a]).bottom().centre(),
                            state_.stack(own[b]).bottom().centre()) <= kBlockerReach)
        return true;
    }
  }
  return false;
}

void CandidateBuilder::addBuiltStackGrasps(BuiltStart& start, StackSet takes, std::size_t moved,
                                           std::size_t onto,
                                           const std::vector<std::size_t>& partners, bool alone) {
  // Only trips that take a focus serve (CandidateBuilder::focused): none, with no partner.
  const bool own = focused(takes);
  if (!own && std::none_of(partners.begin(), partners.end(),
                           [&](std::size_t l) { return focused(takes | stackBit(l)); }))
    return;
  const std::string& moved_id = bottomId(moved);
  const std::string& onto_id = bottomId(onto);
  const TableState& own_after = ownAfter(start, takes);
  const Stack& moved_after = own_after.stack(requireLocation(own_after, moved_id).stack);
  const Stack& onto_after = own_after.stack(requireLocation(own_after, onto_id).stack);
  if (!mayStandOn(moved_after.bottom(), onto_after.top(), model_)) return;
  const double pick = best_angle_[moved];
  const double grasp = best_angle_[onto];
  if (alone) {
    addBuilt(start, takes, ActionKind::StackGrasp, [&](const TableState& s) {
      return stackThenGrasp(s, moved_id, onto_id, pick, grasp, nullptr, model_);
    });
  }
  // Which partners a multi-object grasp can take after the stack: the rule looks at the two
  // units alone, so it is checked on the trip's stacks alone with the partner added. Not even
  // the stack is planned when no trip with a partner could pay (addBuilt's first test).
  // Nor when none is within the grasp height window of the result, known before the stack is.
  const ItemLocation moved_unit = wholeStackOf(own_after, moved_id);
  const std::size_t onto_at = requireLocation(own_after, onto_id).stack;
  const double result_height = wholeHeight(stackedResult(own_after, moved_unit, onto_at), model_);
  // And the result stands on onto's bottom item, where the start left it, which places the
  // jaws of a multi-object grasp (multiGraspGeometry).
  const Vec2 onto_centre = unitCentre(own_after, {onto_at, 0});
  const double onto_radius = unitGraspRadius(own_after, {onto_at, 0}, model_);
  const double least = start.cost.expected_seconds + cost_.leastSeconds(ActionKind::StackGrasp);
  std::vector<std::size_t> paying;
  for (const std::size_t l : partners) {
    const StackSet with_l = takes | stackBit(l);
    if (focused(with_l) &&
        withinHeightWindow(result_height, wholeHeight(state_.stack(l), model_), model_) &&
        withinJawReach(onto_centre, onto_radius, unitCentre(state_, {l, 0}),
                       unitGraspRadius(state_, {l, 0}, model_), model_) &&
        !useless(with_l, least, start.blocked, start.toward & ~with_l))
      paying.push_back(l);
  }
  if (paying.empty()) return;
  Result<StackMove> move = planStack(own_after, moved_unit, onto_at, pick, model_);
  if (!move) return;
  const TableState stacked = applyNominal(own_after, Action{*move.value});
  const ItemLocation result = wholeStackOf(stacked, moved_id);
  for (const std::size_t l : paying) {
    TableState with = stacked;
    const std::size_t at = with.addStack(state_.stack(l).items);
    if (!checkMultiGrasp(with, result, {at, 0}, model_)) continue;
    const std::string& partner = bottomId(l);
    addBuilt(start, takes | stackBit(l), ActionKind::StackGrasp, [&](const TableState& s) {
      return stackThenGrasp(s, moved_id, onto_id, pick, grasp, &partner, model_);
    });
  }
}

// i onto j as a bare stack, then, with each of j's nearest partners k: k onto the built unit,
// or the built unit onto k, each grasped alone or with a neighbour; a neighbour m of j onto k,
// grasped with the built unit; a multi-object grasp or a pull-grasp of the built unit and k.
// With build_only_when_cheaper, a bare stack that costs at least a single trip of i is followed
// only by the pull-grasps, the pattern that pays most often: the stack lifts j's grasp height
// into the window of k, which a pull then brings within reach. It is off by default since the
// cell's moves are timed once (CellMotion::time) and the final action is pruned before it is
// planned: all of them after such a stack then cost a Tier 1 decision 7 ms more, not 46 ms,
// and consolidate needs them to stay within 0.5% of the least time on the tables of a bowl,
// two cups and a utensil in tests/core/planning/test_bare_chains.cpp.
void CandidateBuilder::addBuiltStacks(std::size_t i, std::size_t j, const StackMove& build,
                                      const ActionEstimate& built, StackSet blocked) {
  const Action first{build};
  BuiltStart start{first, built, blocked};
  if (chain_ != nullptr && (stackBit(i) & chain_->far) != 0) {
    addFarStackGrasps(start, i, j);
    return;
  }
  const bool pulls_only =
      options_.build_only_when_cheaper && !(built.expected_seconds < single_seconds_[i]);
  const std::string& unit_id = bottomId(j);  // the built unit stands on j's bottom item
  const StackSet takes = stackBit(i) | stackBit(j);
  // A pull or a multi-object grasp needs the two grasp heights within the multi-object
  // threshold: the built unit's is known before any of them is planned.
  const Stack built_unit = stackedResult(state_, unit(i), j);
  const double unit_height = wholeHeight(built_unit, model_);
  const std::vector<std::size_t> others = partners(j, {i, j}, static_cast<int>(n_));
  const std::size_t near =
      std::min(others.size(), static_cast<std::size_t>(std::max(0, options_.build_partners)));
  // The built unit onto a stack beyond j's build_partners nearest, grasped with one near it
  // (CandidateOptions::far_stacks). Only where one is within the result's height window and
  // the jaws' reach: the result stands on k's bottom item, so both are known before the state
  // after the bare stack is made.
  for (std::size_t r = near; r < others.size() && options_.far_stacks && !pulls_only; ++r) {
    const std::size_t k = others[r];
    // The unit stands on j's bottom item, and only what stands no wider goes onto k.
    if (!mayStandOn(state_.stack(j).bottom(), state_.stack(k).top(), model_) ||
        (focus_ != 0 && !focused(takes | stackBit(k))))
      continue;
    const double on_k = wholeHeight(stackedResult(built_unit, 0, state_.stack(k)), model_);
    const std::vector<std::size_t> near_k = pairPartners(k, {i, j, k});
    const double least = built.expected_seconds + cost_.leastSeconds(ActionKind::StackGrasp);
    if (std::none_of(near_k.begin(), near_k.end(), [&](std::size_t l) {
          return withinHeightWindow(on_k, wholeHeight(state_.stack(l), model_), model_) &&
                 reachesPulled(k, {0.0, 0.0}, l) &&
                 !useless(takes | stackBit(k) | stackBit(l), least, blocked);
        }))
      continue;
    addBuiltStackGrasps(start, takes | stackBit(k), j, k, near_k, false);
  }
  for (const std::size_t k : std::vector<std::size_t>(
           others.begin(), others.begin() + static_cast<std::ptrdiff_t>(near))) {
    const std::string& third = bottomId(k);
    const StackSet with_k = takes | stackBit(k);
    // A rest's builder (part_trips.cpp) takes its focus as one of the first three stacks only.
    if (focus_ != 0 && !focused(with_k)) continue;
    const bool pairs =
        withinHeightWindow(unit_height, wholeHeight(state_.stack(k), model_), model_);
    if (pairs) {
      addBuilt(start, with_k, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, unit_id, third, model_); });
      addBuilt(start, with_k, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, third, unit_id, model_); });
    }
    if (pulls_only) continue;
    addBuiltStackGrasps(start, with_k, k, j, pairPartners(j, {i, j, k}));
    addBuiltStackGrasps(start, with_k, j, k, pairPartners(k, {i, j, k}));
    // A stack onto k keeps k's bottom item, which alone places a multi-object grasp's jaws:
    // too far from the built unit now, too far after any stack onto k.
    const bool k_reaches_unit =
        multiGraspGeometry(state_, {k, 0}, {j, 0}, model_).lateral_distance <
        model_.rules.grasp_opening;
    for (const std::size_t m :
         k_reaches_unit ? buildPartners(j, {i, j, k}) : std::vector<std::size_t>{}) {
      if (!mayStandOn(state_.stack(m).bottom(), state_.stack(k).top(), model_) ||
          !withinHeightWindow(wholeHeight(stackedResult(state_, {m, 0}, k), model_), unit_height,
                              model_))
        continue;
      const std::string& fourth = bottomId(m);
      const double pick = best_angle_[m];
      addBuilt(start, with_k | stackBit(m), ActionKind::StackGrasp, [&](const TableState& s) {
        return stackThenGrasp(s, fourth, third, pick, 0.0, &unit_id, model_);
      });
    }
    if (pairs) {
      addBuilt(
          start, with_k, ActionKind::Grasp,
          [&](const TableState& s) { return multiGraspOf(s, unit_id, third, model_); }, false);
    }
  }
}

// A bare pull of i toward j, then with each of i's nearest partners k: a multi-object grasp of
// i and k, a pull-grasp of i and k either way, or k onto i or onto j, grasped with the other of
// the two; or j onto i where the pull left it, grasped with a partner of i (found on 2 of 5391
// random tables: a bowl pulled toward another, which is then stacked into it where the first
// now stands beside a cup, and the two bowls grasped with the cup). The
// pull-grasp after the pull takes i from where the pull left it: out of the way of a trip that
// goes between the two (interleaved_trips.cpp), where the least time on a table of forks was
// found to pull one fork twice.
void CandidateBuilder::addBuiltPulls(std::size_t i, std::size_t j, const Pull& pull,
                                     const ActionEstimate& pulled, StackSet blocked) {
  if (!options_.build_stacks) return;
  const Action first{pull};
  BuiltStart start{first, pulled, blocked, stackBit(j)};
  const std::string& moved = bottomId(i);
  const std::string& toward = bottomId(j);
  // A pull moves a stack and changes no grasp height.
  const double moved_height = wholeHeight(state_.stack(i), model_);
  const double toward_height = wholeHeight(state_.stack(j), model_);
  // A chain's far pull (CandidateOptions::far_pulls) is followed only by what it was sought
  // for: a grasp of the unit, where it stands or stacked onto a stack i now reaches, with i.
  if (chain_ != nullptr && ((stackBit(i) | stackBit(j)) & chain_->far) != 0) {
    const std::size_t u = static_cast<std::size_t>(std::countr_zero(chain_->unit));
    const std::string& built = bottomId(u);
    if (withinHeightWindow(moved_height, wholeHeight(state_.stack(u), model_), model_)) {
      addBuilt(
          start, stackBit(i) | stackBit(u), ActionKind::Grasp,
          [&](const TableState& s) { return multiGraspOf(s, moved, built, model_); }, false);
    }
    if (options_.stacks_beside_pull) addStacksBesidePull(start, i, j, pull);
    return;
  }
  for (const std::size_t k : buildPartners(i, {i, j})) {
    const std::string& third = bottomId(k);
    const double pick = best_angle_[k];
    const StackSet all = stackBit(i) | stackBit(j) | stackBit(k);
    if (focus_ != 0 && !focused(all)) continue;  // as in addBuiltStacks
    const Item& k_bottom = state_.stack(k).bottom();
    if (withinHeightWindow(moved_height, wholeHeight(state_.stack(k), model_), model_)) {
      const StackSet pair = stackBit(i) | stackBit(k);
      addBuilt(
          start, pair, ActionKind::Grasp,
          [&](const TableState& s) { return multiGraspOf(s, moved, third, model_); }, false);
      addBuilt(start, pair, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, moved, third, model_); });
      addBuilt(start, pair, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, third, moved, model_); });
    }
    if (mayStandOn(k_bottom, state_.stack(i).top(), model_) &&
        withinHeightWindow(wholeHeight(stackedResult(state_, {k, 0}, i), model_), toward_height,
                           model_)) {
      addBuilt(start, all, ActionKind::StackGrasp, [&](const TableState& s) {
        return stackThenGrasp(s, third, moved, pick, 0.0, &toward, model_);
      });
    }
    if (mayStandOn(k_bottom, state_.stack(j).top(), model_) &&
        withinHeightWindow(wholeHeight(stackedResult(state_, {k, 0}, j), model_), moved_height,
                           model_)) {
      addBuilt(start, all, ActionKind::StackGrasp, [&](const TableState& s) {
        return stackThenGrasp(s, third, toward, pick, 0.0, &moved, model_);
      });
    }
  }
  // j onto i, where the pull brought them together, grasped with a partner near i. Grasped
  // alone, or with i onto j, they never paid on the tables checked, where a stack-grasp takes
  // the same two without the pull; they are left out for the time of a decision (it cost the
  // 2000-episode evaluation 0.6 s), a restriction without a proof (trip_candidates.h).
  const StackSet pair = stackBit(i) | stackBit(j);
  addBuiltStackGrasps(start, pair, j, i, pairPartners(i, {i, j}), false);
  if (options_.stacks_beside_pull) addStacksBesidePull(start, i, j, pull);
}

// Each stack k onto another m, grasped with i where the pull left it. A stack onto m keeps m's
// bottom item, which places the jaws of that grasp: the m near enough to i are known before any
// k is.
void CandidateBuilder::addStacksBesidePull(BuiltStart& start, std::size_t i, std::size_t j,
                                           const Pull& pull) {
  const double moved_height = wholeHeight(state_.stack(i), model_);
  const std::vector<std::size_t> others = buildPartners(i, {i, j});
  std::vector<std::size_t> beside;
  for (const std::size_t m : others) {
    if (reachesPulled(i, pull.displacement, m)) beside.push_back(m);
  }
  if (beside.empty()) return;
  const std::string& moved = bottomId(i);
  // The stack moved onto m from anywhere on the table (CandidateOptions::far_stacks).
  const std::vector<std::size_t> movers =
      options_.far_stacks ? partners(i, {i, j}, static_cast<int>(n_)) : others;
  for (const std::size_t k : movers) {
    const std::string& third = bottomId(k);
    const double pick = best_angle_[k];
    const Item& k_bottom = state_.stack(k).bottom();
    for (const std::size_t m : beside) {
      if (m == k || !mayStandOn(k_bottom, state_.stack(m).top(), model_) ||
          !withinHeightWindow(wholeHeight(stackedResult(state_, {k, 0}, m), model_), moved_height,
                              model_))
        continue;
      const std::string& onto = bottomId(m);
      addBuilt(start, stackBit(i) | stackBit(k) | stackBit(m), ActionKind::StackGrasp,
               [&](const TableState& s) {
                 return stackThenGrasp(s, third, onto, pick, 0.0, &moved, model_);
               });
    }
  }
}

void CandidateBuilder::addFarStackGrasps(BuiltStart& start, std::size_t i, std::size_t j) {
  // What farStacks sought it for: the result within the unit's height window.
  const std::size_t u = static_cast<std::size_t>(std::countr_zero(chain_->unit));
  const double result_height = wholeHeight(stackedResult(state_, unit(i), j), model_);
  if (!withinHeightWindow(result_height, wholeHeight(state_.stack(u), model_), model_)) return;
  const std::string& result_id = bottomId(j);
  const std::string& unit_id = bottomId(u);
  const StackSet takes = stackBit(i) | stackBit(j) | stackBit(u);
  addBuilt(start, takes, ActionKind::PullGrasp,
           [&](const TableState& s) { return pullThenGrasp(s, result_id, unit_id, model_); });
  addBuilt(start, takes, ActionKind::PullGrasp,
           [&](const TableState& s) { return pullThenGrasp(s, unit_id, result_id, model_); });
  addBuilt(
      start, takes, ActionKind::Grasp,
      [&](const TableState& s) { return multiGraspOf(s, result_id, unit_id, model_); }, false);
}

}  // namespace busboy::trip_builder
