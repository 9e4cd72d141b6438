#include "sim/time_model_cost.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

// The bits of `value`, as bytes a key compares exactly.
void appendBits(std::string& key, double value) {
  const auto bits = std::bit_cast<std::array<char, sizeof(double)>>(value);
  key.append(bits.data(), bits.size());
}

}  // namespace

TimeModelCost::TimeModelCost(const TimeModel& time, const PlanningModel& model,
                             const NoiseModel& noise, double drop_penalty_s)
    : time_(time), model_(model), outcomes_(model, noise), drop_penalty_s_(drop_penalty_s) {
  if (!(drop_penalty_s >= 0.0))
    throw std::invalid_argument("TimeModelCost: the drop penalty must not be negative");
}

double TimeModelCost::recoverySeconds(const TableState& state, ItemLocation unit) const {
  // What is grasped and where decides the time: the ids of the unit and its exact place (a
  // rounded one would make the cached value depend on which nearby place came first).
  const Stack& s = state.stack(unit.stack);
  // Built in a buffer of the thread's own, which keeps its capacity: a lookup allocates nothing.
  thread_local std::string key;
  key.clear();
  appendBits(key, s.bottom().x);
  appendBits(key, s.bottom().y);
  for (std::size_t level = unit.level; level < s.size(); ++level) {
    appendBits(key, static_cast<double>(s.items[level].id.size()));  // then the id
    key += s.items[level].id;
  }
  {
    const std::lock_guard lock(cache_mutex_);
    if (const auto it = recovery_cache_.find(key); it != recovery_cache_.end()) return it->second;
  }
  // The first rim point of four that the arm reaches; no single grasp at all charges nothing
  // here (the planner then has no single trip for the unit either and says so).
  double seconds = 0.0;
  for (const double angle :
       {0.0, 0.5 * std::numbers::pi, std::numbers::pi, 1.5 * std::numbers::pi}) {
    const Result<double> t =
        time_.seconds(Action{makeSingleGrasp(state, unit, angle, model_)}, state);
    if (!t) continue;  // out of reach at this rim point
    seconds = *t;
    break;
  }
  const std::lock_guard lock(cache_mutex_);
  recovery_cache_.emplace(key, seconds);
  return seconds;
}

double TimeModelCost::leastSecondsOf(const Action& action, const TableState& before) const {
  const Result<double> nominal = time_.seconds(action, before);
  return nominal ? *nominal : leastSeconds(kindOf(action));
}

Result<ActionEstimate> TimeModelCost::estimate(const Action& action,
                                               const TableState& before) const {
  const Result<double> nominal = time_.seconds(action, before);
  if (!nominal) return Result<ActionEstimate>::refused(nominal.reason);
  return Result<ActionEstimate>::success(estimateFrom(*nominal, action, before));
}

std::optional<ActionEstimate> TimeModelCost::estimateUnless(
    const Action& action, const TableState& before,
    const std::function<bool(double least)>& too_dear) const {
  const Result<double> nominal = time_.seconds(action, before);
  if (!nominal || too_dear(*nominal)) return std::nullopt;
  return estimateFrom(*nominal, action, before);
}

ActionEstimate TimeModelCost::estimateFrom(double nominal, const Action& action,
                                           const TableState& before) const {
  ActionEstimate e;
  e.seconds = nominal;
  e.expected_seconds = e.seconds;
  const NoiseModel& noise = outcomes_.noise();
  if (noise.isOff()) return e;
  double success = 1.0;
  const auto charge = [&](double p, const TableState& state, ItemLocation unit) {
    p = std::clamp(p, 0.0, 1.0);
    if (p <= 0.0) return;
    success *= 1.0 - p;
    e.expected_seconds += p * (recoverySeconds(state, unit) + noise.drop_share * drop_penalty_s_);
  };
  if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    const ItemLocation moved = requireLocation(before, sg->stack.moved);
    const ItemLocation onto = requireLocation(before, sg->stack.onto);
    const Stack& source = before.stack(moved.stack);
    const Item& lowest = source.items[moved.level];
    double p = outcomes_.graspFailureProbability(source, moved.level);
    if (lowest.kind == Kind::Utensil) p += noise.utensil_slip;
    if (noise.stack_placement_sigma > 0.0) {
      const double tolerance = outcomes_.stackPlacementTolerance(lowest, before.item(onto));
      const double sigma = noise.stack_placement_sigma;
      p += std::exp(-tolerance * tolerance / (2.0 * sigma * sigma));
    }
    charge(p, before, moved);
  }
  if (const Grasp* grasp = finalGrasp(action)) {
    const TableState state = whatTheGraspTakes(before, action).before_grasp;
    const bool multi = grasp->targets.size() == 2;
    for (const std::string& id : grasp->targets) {
      const ItemLocation unit = requireLocation(state, id);
      double p = outcomes_.graspFailureProbability(state.stack(unit.stack), unit.level);
      if (!multi && state.item(unit).kind == Kind::Utensil) p += noise.utensil_slip;
      if (multi) p += 0.5 * noise.multi_grasp_slip;
      charge(p, state, unit);
    }
  }
  e.failure_probability = 1.0 - success;
  return e;
}

}  // namespace busboy
