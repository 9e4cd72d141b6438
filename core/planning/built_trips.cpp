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

std::vector<std::size_t> members(StackSet set) {
  std::vector<std::size_t> out;
  for (StackSet rest = set; rest != 0; rest &= rest - 1)
    out.push_back(static_cast<std::size_t>(std::countr_zero(rest)));
  return out;
}

}  // namespace

std::vector<std::size_t> CandidateBuilder::partners(std::size_t k,
                                                    std::initializer_list<std::size_t> used,
                                                    int limit) const {
  std::vector<std::size_t> out;
  for (const std::size_t p : ranked_[k]) {
    if (static_cast<int>(out.size()) >= limit) break;
    if (std::find(used.begin(), used.end(), p) != used.end() || !whole_[p]) continue;
    out.push_back(p);
  }
  return out;
}

void CandidateBuilder::addBuilt(const Action& first, const ActionEstimate& first_cost,
                                StackSet takes, StackSet blocked, ActionKind kind,
                                const FinalAction& final, bool others_can_refuse) {
  // Made with the trip's stacks alone, then checked against each other stack within reach on
  // its own: the rules refuse an action for other items one item at a time (a clearance or a
  // corridor), so it is refused with every stack there exactly when some one of them refuses
  // it, and it waits for those to be gone. That is cheaper than the whole table, and where
  // nothing refuses it the candidate is the same.
  // First with the least the final action can cost, before it is planned and costed (most
  // are left out here), then with what it costs.
  if (!focused(takes) ||
      useless(takes, first_cost.expected_seconds + cost_.leastSeconds(kind), blocked))
    return;
  const std::vector<std::size_t> own = members(takes);
  const TableState own_after = applyNominal(only(own), first);
  std::optional<Action> f = final(own_after);
  if (!f) return;
  const auto e = estimate(*f, own_after);
  if (!e) return;
  const double seconds = first_cost.expected_seconds + e->expected_seconds;
  if (useless(takes, seconds, blocked)) return;
  StackSet more = 0;
  for (std::size_t k = 0; others_can_refuse && k < n_; ++k) {
    if ((takes & stackBit(k)) != 0 || !withinReach(k, own)) continue;
    std::vector<std::size_t> with = own;
    with.push_back(k);
    if (!final(applyNominal(only(with), first))) more |= stackBit(k);
  }
  const int items = static_cast<int>(whatTheGraspTakes(own_after, *f).lifted.size());
  add(TripCandidate{
      {first, std::move(*f)}, {first_cost, *e}, seconds, takes, blocked | more, items});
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

void CandidateBuilder::addBuiltStackGrasps(const Action& first, const ActionEstimate& first_cost,
                                           StackSet takes, StackSet blocked, std::size_t moved,
                                           std::size_t onto,
                                           const std::vector<std::size_t>& partners) {
  const std::string& moved_id = bottomId(moved);
  const std::string& onto_id = bottomId(onto);
  const double pick = best_angle_[moved];
  const double grasp = best_angle_[onto];
  addBuilt(first, first_cost, takes, blocked, ActionKind::StackGrasp, [&](const TableState& s) {
    return stackThenGrasp(s, moved_id, onto_id, pick, grasp, nullptr, model_);
  });
  // Which partners a multi-object grasp can take after the stack: the rule looks at the two
  // units alone, so it is checked on the trip's stacks alone with the partner added.
  const TableState own_after = applyNominal(only(members(takes)), first);
  Result<StackMove> move = planStack(own_after, wholeStackOf(own_after, moved_id),
                                     requireLocation(own_after, onto_id).stack, pick, model_);
  if (!move) return;
  const TableState stacked = applyNominal(own_after, Action{*move.value});
  const ItemLocation result = wholeStackOf(stacked, moved_id);
  for (const std::size_t l : partners) {
    if (!(multiGraspGeometry(state_, {onto, 0}, {l, 0}, model_).lateral_distance <
          model_.rules.grasp_opening))
      continue;  // the result stands on onto's bottom item, which places the jaws
    TableState with = stacked;
    const std::size_t at = with.addStack(state_.stack(l).items);
    if (!checkMultiGrasp(with, result, {at, 0}, model_)) continue;
    const std::string& partner = bottomId(l);
    addBuilt(first, first_cost, takes | stackBit(l), blocked, ActionKind::StackGrasp,
             [&](const TableState& s) {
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
  const bool pulls_only =
      options_.build_only_when_cheaper && !(built.expected_seconds < single_seconds_[i]);
  const std::string& unit_id = bottomId(j);  // the built unit stands on j's bottom item
  const StackSet takes = stackBit(i) | stackBit(j);
  // A pull needs the two grasp heights within the multi-object threshold: the built unit's is
  // known before any pull is planned.
  const double unit_height =
      graspHeight(stackedResult(state_, unit(i), j), 0, model_.cell.tableware, model_.cell.gripper);
  for (const std::size_t k : buildPartners(j, {i, j})) {
    const std::string& third = bottomId(k);
    const StackSet with_k = takes | stackBit(k);
    const double k_height =
        graspHeight(state_.stack(k), 0, model_.cell.tableware, model_.cell.gripper);
    if (std::abs(unit_height - k_height) <= model_.rules.multi_grasp_height_threshold + 1e-12) {
      addBuilt(first, built, with_k, blocked, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, unit_id, third, model_); });
      addBuilt(first, built, with_k, blocked, ActionKind::PullGrasp,
               [&](const TableState& s) { return pullThenGrasp(s, third, unit_id, model_); });
    }
    if (pulls_only) continue;
    addBuiltStackGrasps(first, built, with_k, blocked, k, j, pairPartners(j, {i, j, k}));
    addBuiltStackGrasps(first, built, with_k, blocked, j, k, pairPartners(k, {i, j, k}));
    // A stack onto k keeps k's bottom item, which alone places a multi-object grasp's jaws:
    // too far from the built unit now, too far after any stack onto k.
    const bool k_reaches_unit =
        multiGraspGeometry(state_, {k, 0}, {j, 0}, model_).lateral_distance <
        model_.rules.grasp_opening;
    for (const std::size_t m :
         k_reaches_unit ? buildPartners(j, {i, j, k}) : std::vector<std::size_t>{}) {
      const std::string& fourth = bottomId(m);
      const double pick = best_angle_[m];
      addBuilt(first, built, with_k | stackBit(m), blocked, ActionKind::StackGrasp,
               [&](const TableState& s) {
                 return stackThenGrasp(s, fourth, third, pick, 0.0, &unit_id, model_);
               });
    }
    addBuilt(
        first, built, with_k, blocked, ActionKind::Grasp,
        [&](const TableState& s) { return multiGraspOf(s, unit_id, third, model_); }, false);
  }
}

// A bare pull of i toward j, then with each of i's nearest partners k: a multi-object grasp of
// i and k, or k onto i or onto j, grasped with the other of the two.
void CandidateBuilder::addBuiltPulls(std::size_t i, std::size_t j, const Pull& pull,
                                     const ActionEstimate& pulled, StackSet blocked) {
  if (!options_.build_stacks) return;
  const Action first{pull};
  const std::string& moved = bottomId(i);
  const std::string& toward = bottomId(j);
  for (const std::size_t k : buildPartners(i, {i, j})) {
    const std::string& third = bottomId(k);
    const double pick = best_angle_[k];
    const StackSet all = stackBit(i) | stackBit(j) | stackBit(k);
    addBuilt(
        first, pulled, stackBit(i) | stackBit(k), blocked, ActionKind::Grasp,
        [&](const TableState& s) { return multiGraspOf(s, moved, third, model_); }, false);
    addBuilt(first, pulled, all, blocked, ActionKind::StackGrasp, [&](const TableState& s) {
      return stackThenGrasp(s, third, moved, pick, 0.0, &toward, model_);
    });
    addBuilt(first, pulled, all, blocked, ActionKind::StackGrasp, [&](const TableState& s) {
      return stackThenGrasp(s, third, toward, pick, 0.0, &moved, model_);
    });
  }
}

}  // namespace busboy::trip_builder
