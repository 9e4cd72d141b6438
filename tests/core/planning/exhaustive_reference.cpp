#include "exhaustive_reference.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"

namespace busboy::test {
namespace {

constexpr double kRimAngle = 0.0;

// Every unit a grasp may take: each stack from each level up that the rules let the jaws clamp.
std::vector<ItemLocation> graspableUnits(const TableState& s, const PlanningModel& model) {
  std::vector<ItemLocation> units;
  for (std::size_t k = 0; k < s.stacks().size(); ++k) {
    for (std::size_t level = 0; level < s.stack(k).size(); ++level) {
      if (checkGraspUnit(s, {k, level}, model)) units.push_back({k, level});
    }
  }
  return units;
}

// The grasps that may end a stack-grasp of `move` in `after`: the result stack from each
// level at or below the item it went onto (so the grasp takes what the stack brought
// together), alone or with a unit of another stack.
void addStackGrasps(const StackMove& move, const TableState& after, const PlanningModel& model,
                    std::vector<Action>& out) {
  const ItemLocation onto = requireLocation(after, move.onto);
  const std::vector<ItemLocation> units = graspableUnits(after, model);
  for (const ItemLocation u : units) {
    if (u.stack != onto.stack || u.level > onto.level) continue;
    out.push_back(StackGrasp{move, makeSingleGrasp(after, u, kRimAngle, model)});
    for (const ItemLocation other : units) {
      if (other.stack == u.stack || !checkMultiGrasp(after, u, other, model)) continue;
      out.push_back(StackGrasp{move, makeMultiGrasp(after, u, other, model)});
    }
  }
}

}  // namespace

// The state as a key: every stack bottom to top with its items' exact poses, stacks sorted,
// so two orders of the same independent actions meet in one state.
std::string stateKey(const TableState& s) {
  std::vector<std::string> stacks;
  stacks.reserve(s.stacks().size());
  char buffer[96];
  for (const Stack& st : s.stacks()) {
    std::string k;
    for (const Item& it : st.items) {
      std::snprintf(buffer, sizeof buffer, " %a %a %a/", it.x, it.y, it.theta);
      k += it.id + buffer;
    }
    stacks.push_back(std::move(k));
  }
  std::sort(stacks.begin(), stacks.end());
  std::string all;
  for (const std::string& k : stacks) all += k + "|";
  return all;
}

std::vector<Action> everyAllowedAction(const TableState& s, const PlanningModel& model) {
  std::vector<Action> out;
  const std::vector<ItemLocation> units = graspableUnits(s, model);
  for (std::size_t a = 0; a < units.size(); ++a) {
    out.push_back(makeSingleGrasp(s, units[a], kRimAngle, model));
    for (std::size_t b = a + 1; b < units.size(); ++b) {
      if (units[a].stack != units[b].stack && checkMultiGrasp(s, units[a], units[b], model))
        out.push_back(makeMultiGrasp(s, units[a], units[b], model));
    }
  }
  const std::size_t n = s.stacks().size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      Result<Pull> pull = planPull(s, i, j, model);
      if (!pull) continue;
      const TableState after = applyNominal(s, Action{*pull.value});
      const ItemLocation moved = requireLocation(after, pull.value->moved);
      const ItemLocation toward = requireLocation(after, pull.value->toward);
      if (checkMultiGrasp(after, moved, toward, model))
        out.push_back(PullGrasp{*pull.value, makeMultiGrasp(after, moved, toward, model)});
      out.push_back(std::move(*pull.value));
    }
  }
  for (const ItemLocation u : units) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == u.stack) continue;
      Result<StackMove> move = planStack(s, u, j, kRimAngle, model);
      if (!move) continue;
      addStackGrasps(*move.value, applyNominal(s, Action{*move.value}), model, out);
      out.push_back(std::move(*move.value));
    }
  }
  return out;
}

double minSecondsPerStack(const SimpleTimeModel::Parameters& p) {
  const double grasp = p.sense_and_plan_s + p.grasp_s + p.bin_round_trip_s;
  const double multi = grasp + p.multi_grasp_extra_s;
  const double stack = p.sense_and_plan_s + p.stack_s;
  return std::min({grasp, multi / 2.0, (multi + p.pull_s) / 2.0, stack,
                   (stack + p.grasp_s + p.bin_round_trip_s) / 2.0,
                   (stack + p.grasp_s + p.multi_grasp_extra_s + p.bin_round_trip_s) / 3.0});
}

ReferenceOptimum exhaustiveOptimum(const TableState& start, const PlanningModel& model,
                                   const ActionCost& cost, double seconds_per_stack,
                                   double trip_weight, std::size_t max_expanded) {
  struct Node {
    TableState state;
    double g = 0.0;        // objective so far
    double seconds = 0.0;  // expected seconds so far
    std::string parent;
    std::optional<Action> via;
    bool closed = false;
  };
  struct Open {
    double f;
    double g;
    std::string key;
    bool operator>(const Open& o) const { return f > o.f || (f == o.f && g < o.g); }
  };
  const auto bound = [&](const TableState& s) {
    return seconds_per_stack * static_cast<double>(s.stacks().size());
  };
  std::unordered_map<std::string, Node> nodes;
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  const std::string start_key = stateKey(start);
  nodes.emplace(start_key, Node{start, 0.0, 0.0, "", std::nullopt, false});
  open.push({bound(start), 0.0, start_key});
  ReferenceOptimum result;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    Node& node = nodes.at(top.key);
    if (node.closed || top.g > node.g) continue;
    node.closed = true;
    if (node.state.empty()) {
      result.value = node.g;
      result.expected_seconds = node.seconds;
      for (std::string k = top.key; nodes.at(k).via; k = nodes.at(k).parent) {
        result.actions.push_back(*nodes.at(k).via);
        result.trips += finalGrasp(*nodes.at(k).via) ? 1 : 0;
      }
      std::reverse(result.actions.begin(), result.actions.end());
      return result;
    }
    if (++result.states_expanded > max_expanded) {
      throw std::runtime_error("exhaustive search: more than " + std::to_string(max_expanded) +
                               " states expanded");
    }
    const TableState state = node.state;  // `node` may move when the map grows
    const double g = node.g;
    const double seconds = node.seconds;
    for (Action& action : everyAllowedAction(state, model)) {
      const Result<ActionEstimate> e = cost.estimate(action, state);
      if (!e) continue;
      TableState next = applyNominal(state, action);
      const double next_seconds = seconds + e->expected_seconds;
      const double next_g = g + e->expected_seconds + (finalGrasp(action) ? trip_weight : 0.0);
      std::string key = stateKey(next);
      const auto it = nodes.find(key);
      if (it != nodes.end() && (it->second.closed || it->second.g <= next_g)) continue;
      const double f = next_g + bound(next);
      if (it != nodes.end()) {
        it->second.g = next_g;
        it->second.seconds = next_seconds;
        it->second.parent = top.key;
        it->second.via = std::move(action);
      } else {
        nodes.emplace(
            key, Node{std::move(next), next_g, next_seconds, top.key, std::move(action), false});
      }
      open.push({f, next_g, std::move(key)});
    }
  }
  throw std::runtime_error("exhaustive search: no sequence of actions clears the table");
}

}  // namespace busboy::test
