#include "planning/trip_candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"

namespace busboy {
namespace {

// A stack further than this from the line between two stacks cannot touch a pull's corridor
// or a stacked unit's footprint there: twice the largest footprint radius (a utensil's half
// length or a bowl's rim, 0.085 m) and a margin.
constexpr double kBlockerReach = 0.2;

double rimAngle(int index, int count) { return 2.0 * std::numbers::pi * index / count; }

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

class CandidateBuilder {
 public:
  CandidateBuilder(const CandidateBuilder&) = delete;
  CandidateBuilder& operator=(const CandidateBuilder&) = delete;
  CandidateBuilder(CandidateBuilder&&) = delete;
  CandidateBuilder& operator=(CandidateBuilder&&) = delete;
  ~CandidateBuilder() = default;
  CandidateBuilder(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                   const CandidateOptions& options)
      : state_(state),
        model_(model),
        cost_(cost),
        options_(options),
        n_(state.stacks().size()),
        best_angle_(n_, 0.0),
        single_seconds_(n_, 0.0),
        whole_(n_, false),
        ranked_(n_) {}

  std::vector<TripCandidate> build() {
    for (std::size_t k = 0; k < n_; ++k) addSingles(k);
    const auto near = neighbours();
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = 0; j < n_; ++j) {
        if (i == j || !whole_[i] || !whole_[j] || !(near[i][j] || near[j][i])) continue;
        if (i < j) addMulti(i, j);
        addPullGrasp(i, j);
        addStackGrasps(i, j, near[j]);
      }
    }
    return std::move(out_);
  }

 private:
  ItemLocation unit(std::size_t k) const {
    return {k, lowestGraspableLevel(state_.stack(k), model_.cell.tableware, model_.cell.gripper)};
  }

  // Refused when the cell cannot execute it: then it is not a candidate.
  Result<ActionEstimate> estimate(const Action& action, const TableState& before) const {
    return cost_.estimate(action, before);
  }

  // A trip of one action from the observed state.
  std::optional<TripCandidate> evaluate(Action action, StackSet takes, StackSet blocked_by) const {
    const auto e = estimate(action, state_);
    if (!e) return std::nullopt;
    const int items = static_cast<int>(whatTheGraspTakes(state_, action).lifted.size());
    return TripCandidate{{std::move(action)}, {*e}, e->expected_seconds, takes, blocked_by, items};
  }

  // A built stack: `build` (costing `built`) from the observed state, then `final` from `after`.
  std::optional<TripCandidate> evaluateBuilt(const StackMove& build, const ActionEstimate& built,
                                             const TableState& after, Action final, StackSet takes,
                                             StackSet blocked_by) const {
    const auto e = estimate(final, after);
    if (!e) return std::nullopt;
    const int items = static_cast<int>(whatTheGraspTakes(after, final).lifted.size());
    return TripCandidate{{Action{build}, std::move(final)},
                         {built, *e},
                         built.expected_seconds + e->expected_seconds,
                         takes,
                         blocked_by,
                         items};
  }

  // The cheapest of several ways (rim angles) of one trip, as one candidate.
  std::optional<TripCandidate> cheapest(std::vector<Action> ways, StackSet takes,
                                        StackSet blocked_by) const {
    std::optional<TripCandidate> best;
    for (Action& a : ways) {
      auto c = evaluate(std::move(a), takes, blocked_by);
      if (c && (!best || c->expected_seconds < best->expected_seconds)) best = std::move(c);
    }
    return best;
  }

  void add(std::optional<TripCandidate> candidate) {
    if (candidate) out_.push_back(std::move(*candidate));
  }

  // Every rim angle for a dish (the arm's motion differs by up to 3 s between them); the best
  // one is kept as the stack's angle for the grasps and picks of combined trips.
  void addSingles(std::size_t k) {
    const ItemLocation u = unit(k);
    whole_[k] = u.level == 0;
    const bool dish = isDish(state_.item(u).kind);
    const int angles = dish ? std::max(1, options_.rim_angles) : 1;
    std::vector<Action> ways;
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
  std::vector<std::vector<bool>> neighbours() {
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

  TableState only(std::initializer_list<std::size_t> keep) const {
    std::vector<Stack> stacks;
    for (const std::size_t k : keep) stacks.push_back(state_.stack(k));
    return TableState(state_.table(), std::move(stacks), model_.cell.tableware);
  }

  // The stacks that make a rule refuse what it allows for stacks a and b alone. The rules check
  // other items one by one (corridor, footprint), so each blocker is found on its own.
  template <typename Rule>
  StackSet blockers(std::size_t a, std::size_t b, const Rule& allowed_alone_with) const {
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

  void addMulti(std::size_t i, std::size_t j) {
    if (!checkMultiGrasp(state_, unit(i), unit(j), model_)) return;
    add(evaluate(Action{makeMultiGrasp(state_, unit(i), unit(j), model_)},
                 stackBit(i) | stackBit(j), 0));
  }

  void addPullGrasp(std::size_t i, std::size_t j) {
    const auto plan = [&](const TableState& s) { return planPull(s, 0, 1, model_); };
    Result<Pull> pull = planPull(state_, i, j, model_);
    StackSet blocked = 0;
    if (!pull) {
      pull = plan(only({i, j}));
      if (!pull) return;
      blocked = blockers(i, j, [&](const TableState& s) { return static_cast<bool>(plan(s)); });
      if (blocked == 0) return;  // refused for a reason no removal changes
    }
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
  void addStackGrasps(std::size_t i, std::size_t j, const std::vector<bool>& near_j) {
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
    const StackSet takes = stackBit(i) | stackBit(j);
    const TableState after = applyNominal(state_, Action{*move.value});
    const ItemLocation result{requireLocation(after, move.value->moved).stack, 0};
    add(evaluate(
        Action{StackGrasp{*move.value, makeSingleGrasp(after, result, best_angle_[j], model_)}},
        takes, blocked));
    for (std::size_t k = 0; k < n_; ++k) {
      if (k == i || k == j || !near_j[k] || !whole_[k]) continue;
      const ItemLocation other = requireLocation(after, state_.stack(k).bottom().id);
      if (!checkMultiGrasp(after, result, other, model_)) continue;
      add(evaluate(Action{StackGrasp{*move.value, makeMultiGrasp(after, result, other, model_)}},
                   takes | stackBit(k), blocked));
    }
    if (options_.build_stacks) addBuiltStacks(i, j, *move.value, blocked, near_j);
  }

  // i onto j as a bare stack, where that is cheaper than carrying i alone, then one of j's
  // nearest partners k onto the result and a grasp (of it alone or with a neighbour l of j), or
  // a pull-grasp of the result and k. The second action must be allowed with every other stack
  // still there.
  void addBuiltStacks(std::size_t i, std::size_t j, const StackMove& build, StackSet blocked,
                      const std::vector<bool>& near_j) {
    const auto built = estimate(Action{build}, state_);
    if (!built ||
        (options_.build_only_when_cheaper && !(built->expected_seconds < single_seconds_[i])))
      return;
    const TableState after = applyNominal(state_, Action{build});
    const ItemLocation unit_after{requireLocation(after, build.moved).stack, 0};
    const auto locate = [&](std::size_t k) {
      return requireLocation(after, state_.stack(k).bottom().id);
    };
    const StackSet takes = stackBit(i) | stackBit(j);
    int partners = 0;
    for (const std::size_t k : ranked_[j]) {
      if (partners >= options_.build_partners) break;
      if (k == i || !whole_[k]) continue;
      ++partners;
      const ItemLocation third = locate(k);
      if (Result<StackMove> onto =
              planStack(after, third, unit_after.stack, best_angle_[k], model_)) {
        const TableState after_onto = applyNominal(after, Action{*onto.value});
        const ItemLocation result{requireLocation(after_onto, onto.value->moved).stack, 0};
        add(evaluateBuilt(
            build, *built, after,
            StackGrasp{*onto.value, makeSingleGrasp(after_onto, result, best_angle_[j], model_)},
            takes | stackBit(k), blocked));
        for (std::size_t l = 0; l < n_; ++l) {
          if (l == i || l == j || l == k || !near_j[l] || !whole_[l]) continue;
          const ItemLocation fourth = requireLocation(after_onto, state_.stack(l).bottom().id);
          if (!checkMultiGrasp(after_onto, result, fourth, model_)) continue;
          add(evaluateBuilt(
              build, *built, after,
              StackGrasp{*onto.value, makeMultiGrasp(after_onto, result, fourth, model_)},
              takes | stackBit(k) | stackBit(l), blocked));
        }
      }
      for (const auto& [from, to] : {std::pair{unit_after, third}, std::pair{third, unit_after}}) {
        Result<Pull> pull = planPull(after, from.stack, to.stack, model_);
        if (!pull) continue;
        const TableState after_pull = applyNominal(after, Action{*pull.value});
        Grasp grasp = makeMultiGrasp(after_pull, requireLocation(after_pull, pull.value->moved),
                                     requireLocation(after_pull, pull.value->toward), model_);
        add(evaluateBuilt(build, *built, after, PullGrasp{std::move(*pull.value), std::move(grasp)},
                          takes | stackBit(k), blocked));
      }
    }
  }

  const TableState& state_;
  const PlanningModel& model_;
  const ActionCost& cost_;
  const CandidateOptions& options_;
  std::size_t n_;
  std::vector<double> best_angle_;
  std::vector<double> single_seconds_;  // expected seconds of the best single grasp
  std::vector<bool> whole_;
  std::vector<std::vector<std::size_t>> ranked_;  // the other stacks, nearest first
  std::vector<TripCandidate> out_;
};

}  // namespace

std::vector<TripCandidate> tripCandidates(const TableState& state, const PlanningModel& model,
                                          const ActionCost& cost, const CandidateOptions& options) {
  if (state.stacks().size() > kMaxPlannedStacks) {
    throw std::invalid_argument("the planner handles at most " + std::to_string(kMaxPlannedStacks) +
                                " stacks, the table has " + std::to_string(state.stacks().size()));
  }
  return CandidateBuilder(state, model, cost, options).build();
}

}  // namespace busboy
