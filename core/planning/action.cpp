#include "planning/action.h"

#include "common/format.h"

namespace busboy {
namespace {

std::string point(const Vec3& p) { return formatPoint(p.x, p.y, p.z); }

std::string pose(const GraspPose& g) {
  return point(g.point) + " theta " + formatFixed(g.theta, 3);
}

std::string describeGrasp(const Grasp& g) {
  std::string targets;
  for (const std::string& t : g.targets) targets += (targets.empty() ? "" : ", ") + t;
  return std::string(g.targets.size() > 1 ? "multi-grasp" : "grasp") + " [" + targets + "] at " +
         pose(g.pose);
}

std::string describePull(const Pull& p) {
  return "pull " + p.moved + " toward " + p.toward + " from " + point(p.start) + " theta " +
         formatFixed(p.theta_start, 3) + " to " + point(p.end) + " theta " +
         formatFixed(p.theta_end, 3);
}

std::string describeStack(const StackMove& s) {
  return "stack " + s.moved + " onto " + s.onto + ": pick at " + pose(s.pick) + ", place at " +
         point(s.place) + " theta " + formatFixed(s.theta_place, 3);
}

struct Describer {
  std::string operator()(const Grasp& g) const { return describeGrasp(g); }
  std::string operator()(const Pull& p) const { return describePull(p); }
  std::string operator()(const StackMove& s) const { return describeStack(s); }
  std::string operator()(const PullGrasp& pg) const {
    return "pull-grasp: " + describePull(pg.pull) + "; " + describeGrasp(pg.grasp);
  }
  std::string operator()(const StackGrasp& sg) const {
    return "stack-grasp: " + describeStack(sg.stack) + "; " + describeGrasp(sg.grasp);
  }
};

}  // namespace

std::string_view actionName(const Action& action) {
  switch (action.index()) {
    case 0: return std::get<Grasp>(action).targets.size() > 1 ? "multi-grasp" : "grasp";
    case 1: return "pull";
    case 2: return "stack";
    case 3: return "pull-grasp";
    case 4: return "stack-grasp";
  }
  return "unknown";
}

std::string describe(const Action& action) { return std::visit(Describer{}, action); }

std::string choiceKey(const Action& action) {
  std::string key(actionName(action));
  const auto add = [&](const std::string& a, const std::string& b) { key += " " + a + ">" + b; };
  if (const auto* g = std::get_if<Grasp>(&action)) {
    std::vector<std::string> targets = g->targets;
    std::sort(targets.begin(), targets.end());
    for (const std::string& t : targets) key += " " + t;
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    add(p->moved, p->toward);
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    add(s->moved, s->onto);
  } else if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    add(pg->pull.moved, pg->pull.toward);
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    add(sg->stack.moved, sg->stack.onto);
  }
  return key;
}

const Grasp* finalGrasp(const Action& action) {
  if (const auto* g = std::get_if<Grasp>(&action)) return g;
  if (const auto* pg = std::get_if<PullGrasp>(&action)) return &pg->grasp;
  if (const auto* sg = std::get_if<StackGrasp>(&action)) return &sg->grasp;
  return nullptr;
}

const Pull* pullOf(const Action& action) {
  if (const auto* p = std::get_if<Pull>(&action)) return p;
  if (const auto* pg = std::get_if<PullGrasp>(&action)) return &pg->pull;
  return nullptr;
}

const StackMove* stackMoveOf(const Action& action) {
  if (const auto* s = std::get_if<StackMove>(&action)) return s;
  if (const auto* sg = std::get_if<StackGrasp>(&action)) return &sg->stack;
  return nullptr;
}

std::optional<Action> withItemIds(
    const Action& action,
    const std::function<std::optional<std::string>(const std::string&)>& rename) {
  bool ok = true;
  const auto one = [&](std::string& id) {
    if (const std::optional<std::string> to = rename(id)) {
      id = *to;
    } else {
      ok = false;
    }
  };
  const auto grasp = [&](Grasp& g) {
    for (std::string& id : g.targets) one(id);
  };
  const auto pull = [&](Pull& p) {
    one(p.moved);
    one(p.toward);
  };
  const auto stack = [&](StackMove& s) {
    one(s.moved);
    one(s.onto);
  };
  Action out = action;
  if (auto* g = std::get_if<Grasp>(&out)) grasp(*g);
  if (auto* p = std::get_if<Pull>(&out)) pull(*p);
  if (auto* s = std::get_if<StackMove>(&out)) stack(*s);
  if (auto* pg = std::get_if<PullGrasp>(&out)) {
    pull(pg->pull);
    grasp(pg->grasp);
  }
  if (auto* sg = std::get_if<StackGrasp>(&out)) {
    stack(sg->stack);
    grasp(sg->grasp);
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace busboy
