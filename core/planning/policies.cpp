#include "planning/policies.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/check.h"
#include "common/format.h"
#include "model/stack_geometry.h"
#include "planning/consolidate_policy.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"

namespace busboy {
namespace {

constexpr std::array<std::string_view, 4> kPolicyNames{"random", "pull", "stack", "consolidate"};

double randomRimAngle(Rng& rng) { return rng.uniform(0.0, 2.0 * std::numbers::pi); }

ItemLocation wholeUnit(const TableState& state, std::size_t stack, const PlanningModel& model) {
  return {stack,
          lowestGraspableLevel(state.stack(stack), model.cell.tableware, model.cell.gripper)};
}

// The stack-grasp's second half: grasp the stack that now holds `moved_id`, as a whole.
Grasp graspOfResult(const TableState& before, const StackMove& move, Rng& rng,
                    const PlanningModel& model) {
  const TableState after = applyNominal(before, Action{move});
  const ItemLocation at = requireLocation(after, move.moved);
  return makeSingleGrasp(after, wholeUnit(after, at.stack, model), randomRimAngle(rng), model);
}

// The stacks whose choice (`choice(k)`) is not excluded, in order: all of them when nothing is.
template <typename Choice>
std::vector<std::size_t> openStacks(const TableState& observed, const Exclusions& excluded,
                                    Choice&& choice) {
  std::vector<std::size_t> open;
  open.reserve(observed.stacks().size());
  for (std::size_t k = 0; k < observed.stacks().size(); ++k) {
    if (excluded.empty() || !excluded.excludes(choice(k))) open.push_back(k);
  }
  return open;
}

}  // namespace

std::span<const std::string_view> policyNames() { return kPolicyNames; }

void Exclusions::add(const Action& action) {
  actions_.push_back(action);
  keys_.push_back(choiceKey(action));
}

bool Exclusions::excludes(const Action& action) const {
  if (keys_.empty()) return false;
  return std::find(keys_.begin(), keys_.end(), choiceKey(action)) != keys_.end();
}

Decision Policy::decide(const TableState& observed, Rng& rng) const {
  std::optional<Decision> decision = propose(observed, rng, Exclusions{});
  BUSBOY_CHECK(decision.has_value(),
               "policy '" + std::string(name()) + "' has no action for a table with items");
  return std::move(*decision);
}

void requireItems(const TableState& observed) {
  if (observed.empty()) throw std::invalid_argument("a policy needs a table with items on it");
}

std::unique_ptr<Policy> makePolicy(std::string_view name, const PlanningModel& model,
                                   const ActionCost* cost) {
  static const TripCountCost trip_count;
  if (name == "random") return std::make_unique<RandomPolicy>(model);
  if (name == "pull") return std::make_unique<PullPolicy>(model);
  if (name == "stack") return std::make_unique<StackPolicy>(model);
  if (name == "consolidate")
    return std::make_unique<ConsolidatePolicy>(model, cost ? *cost : trip_count);
  throw std::invalid_argument("unknown policy \"" + std::string(name) +
                              "\" (expected random, pull, stack or consolidate)");
}

std::optional<Decision> singleGraspOfRandomStack(const TableState& observed, Rng& rng,
                                                 const PlanningModel& model,
                                                 std::string_view policy,
                                                 const Exclusions& excluded) {
  const std::vector<std::size_t> open = openStacks(observed, excluded, [&](std::size_t k) {
    return Action{makeSingleGrasp(observed, wholeUnit(observed, k, model), 0.0, model)};
  });
  if (open.empty()) return std::nullopt;
  const std::size_t stack = open[rng.below(open.size())];
  const ItemLocation unit = wholeUnit(observed, stack, model);
  const std::size_t count = observed.stack(stack).size() - unit.level;
  Grasp grasp = makeSingleGrasp(observed, unit, randomRimAngle(rng), model);
  std::string reason =
      std::string(policy) + ": nothing to combine; single grasp of \"" + grasp.targets[0] + "\"";
  if (count > 1) reason += " with the " + std::to_string(count - 1) + " item(s) on it";
  return Decision{std::move(grasp), std::move(reason), nullptr};
}

std::optional<Decision> RandomPolicy::propose(const TableState& observed, Rng& rng,
                                              const Exclusions& excluded) const {
  requireItems(observed);
  // Uniform over the items that can be picked up alone: the top of every stack.
  const auto topOf = [&](std::size_t k) { return ItemLocation{k, observed.stack(k).size() - 1}; };
  const std::vector<std::size_t> open = openStacks(observed, excluded, [&](std::size_t k) {
    return Action{makeSingleGrasp(observed, topOf(k), 0.0, model_)};
  });
  if (open.empty()) return std::nullopt;
  const std::size_t chosen = open[rng.below(open.size())];
  const ItemLocation top{chosen, observed.stack(chosen).size() - 1};
  Grasp grasp = makeSingleGrasp(observed, top, randomRimAngle(rng), model_);
  std::string reason = "random: picked \"" + grasp.targets[0] + "\" at random";
  if (top.level > 0) reason += " (top of a stack of " + std::to_string(top.level + 1) + ")";
  return Decision{std::move(grasp), std::move(reason), nullptr};
}

std::optional<Decision> PullPolicy::propose(const TableState& observed, Rng& rng,
                                            const Exclusions& excluded) const {
  requireItems(observed);
  const std::size_t n = observed.stacks().size();
  // 1. A multi-object grasp possible right away.
  double best_lateral = std::numeric_limits<double>::infinity();
  std::optional<std::pair<ItemLocation, ItemLocation>> best_pair;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const ItemLocation a{i, 0};
      const ItemLocation b{j, 0};
      if (!checkMultiGrasp(observed, a, b, model_)) continue;
      if (!excluded.empty() && excluded.excludes(Action{makeMultiGrasp(observed, a, b, model_)}))
        continue;
      const double lateral = multiGraspGeometry(observed, a, b, model_).lateral_distance;
      if (lateral < best_lateral) {
        best_lateral = lateral;
        best_pair = std::pair{a, b};
      }
    }
  }
  if (best_pair) {
    Grasp grasp = makeMultiGrasp(observed, best_pair->first, best_pair->second, model_);
    std::string reason = "pull: \"" + grasp.targets[0] + "\" and \"" + grasp.targets[1] +
                         "\" can be grasped together now (" + formatMetres(best_lateral) +
                         " apart)";
    return Decision{std::move(grasp), std::move(reason), nullptr};
  }
  // 2. A pull that brings two stacks together for a multi-object grasp; the shortest drag.
  double best_travel = std::numeric_limits<double>::infinity();
  std::optional<Pull> best_pull;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      Result<Pull> planned = planPull(observed, i, j, model_);
      if (!planned) continue;
      if (!excluded.empty() && excluded.excludes(Action{PullGrasp{*planned.value, Grasp{}}}))
        continue;
      const double travel = norm(planned.value->displacement);
      if (travel < best_travel) {
        best_travel = travel;
        best_pull = std::move(planned.value);
      }
    }
  }
  if (best_pull) {
    const TableState after = applyNominal(observed, Action{*best_pull});
    const ItemLocation a = requireLocation(after, best_pull->moved);
    const ItemLocation b = requireLocation(after, best_pull->toward);
    Grasp grasp = makeMultiGrasp(after, a, b, model_);
    std::string reason = "pull: drag \"" + best_pull->moved + "\" " + formatMetres(best_travel) +
                         " to \"" + best_pull->toward + "\", then grasp both";
    return Decision{PullGrasp{std::move(*best_pull), std::move(grasp)}, std::move(reason), nullptr};
  }
  // 3. Nothing can be combined.
  return singleGraspOfRandomStack(observed, rng, model_, name(), excluded);
}

std::optional<Decision> StackPolicy::propose(const TableState& observed, Rng& rng,
                                             const Exclusions& excluded) const {
  requireItems(observed);
  const std::size_t n = observed.stacks().size();
  const auto closest_stack = [&](auto&& eligible_source, auto&& eligible_target,
                                 double rim_angle) -> std::optional<StackMove> {
    double best = std::numeric_limits<double>::infinity();
    std::optional<StackMove> chosen;
    for (std::size_t i = 0; i < n; ++i) {
      if (!eligible_source(observed.stack(i))) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j || !eligible_target(observed.stack(j))) continue;
        Result<StackMove> planned = planStack(observed, {i, 0}, j, rim_angle, model_);
        if (!planned) continue;
        if (!excluded.empty() && excluded.excludes(Action{StackGrasp{*planned.value, Grasp{}}}))
          continue;
        const double d =
            distance(observed.stack(i).bottom().centre(), observed.stack(j).top().centre());
        if (d < best) {
          best = d;
          chosen = std::move(planned.value);
        }
      }
    }
    return chosen;
  };
  const double rim_angle = randomRimAngle(rng);
  // 1. Utensils onto bowls first: a utensil lying on the table into a bowl, then grasp the bowl.
  const auto loose_utensil = [](const Stack& s) { return s.bottom().kind == Kind::Utensil; };
  const auto open_bowl = [](const Stack& s) { return s.top().kind == Kind::Bowl; };
  if (auto move = closest_stack(loose_utensil, open_bowl, rim_angle)) {
    Grasp grasp = graspOfResult(observed, *move, rng, model_);
    std::string reason = "stack: utensils onto bowls first; \"" + move->moved + "\" into \"" +
                         move->onto + "\", then grasp the bowl";
    return Decision{StackGrasp{std::move(*move), std::move(grasp)}, std::move(reason), nullptr};
  }
  // 2. One existing stack onto another, then grasp the result.
  const auto any = [](const Stack&) { return true; };
  if (auto move = closest_stack(any, any, rim_angle)) {
    Grasp grasp = graspOfResult(observed, *move, rng, model_);
    std::string reason =
        "stack: \"" + move->moved + "\" onto \"" + move->onto + "\", then grasp the stack";
    return Decision{StackGrasp{std::move(*move), std::move(grasp)}, std::move(reason), nullptr};
  }
  // 3. Nothing can be stacked.
  return singleGraspOfRandomStack(observed, rng, model_, name(), excluded);
}

}  // namespace busboy
