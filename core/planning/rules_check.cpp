// isAllowed(): checks a whole action, as a policy or the operator proposes it, against the rules
// by planning the same primitive again and comparing.
#include <cmath>
#include <numbers>

#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"

namespace busboy {
namespace {

constexpr double kPoseTolerance = 1e-6;

bool nearlyEqual(const Vec3& a, const Vec3& b) {
  return std::abs(a.x - b.x) <= kPoseTolerance && std::abs(a.y - b.y) <= kPoseTolerance &&
         std::abs(a.z - b.z) <= kPoseTolerance;
}

bool nearlyEqualAxis(double a, double b) {
  const double d = std::abs(wrapAxisAngle(a) - wrapAxisAngle(b));
  return std::min(d, std::numbers::pi - d) <= kPoseTolerance;
}

bool nearlyEqual(const GraspPose& a, const GraspPose& b) {
  return nearlyEqual(a.point, b.point) && nearlyEqualAxis(a.theta, b.theta);
}

// The rim angle a dish grasp point implies (0 for utensils, whose pose has no free angle).
double rimAngleOf(const TableState& state, ItemLocation unit, const Vec3& point) {
  const Vec2 c = unitCentre(state, unit);
  return std::atan2(point.y - c.y, point.x - c.x);
}

Result<void> graspAllowed(const Grasp& grasp, const TableState& state, const PlanningModel& model) {
  if (grasp.targets.empty() || grasp.targets.size() > 2) {
    return Result<void>::refused("a grasp takes one or two targets, not " +
                                 std::to_string(grasp.targets.size()));
  }
  std::vector<ItemLocation> units;
  for (const std::string& id : grasp.targets) {
    const auto loc = state.locate(id);
    if (!loc) return Result<void>::refused("grasp: no item \"" + id + "\" on the table");
    units.push_back(*loc);
  }
  if (units.size() == 1) {
    if (Result<void> v = checkGraspUnit(state, units[0], model); !v) return v;
    const GraspPose expected =
        singleGraspPose(state, units[0], rimAngleOf(state, units[0], grasp.pose.point), model);
    if (!nearlyEqual(expected, grasp.pose)) {
      return Result<void>::refused("grasp of \"" + grasp.targets[0] +
                                   "\" is not at a grasp candidate");
    }
    return Result<void>::success();
  }
  if (Result<void> v = checkMultiGrasp(state, units[0], units[1], model); !v) return v;
  if (!nearlyEqual(multiGraspPose(state, units[0], units[1], model), grasp.pose)) {
    return Result<void>::refused("multi-grasp of \"" + grasp.targets[0] + "\" and \"" +
                                 grasp.targets[1] + "\" is not centred between their grasp points");
  }
  return Result<void>::success();
}

Result<void> pullAllowed(const Pull& pull, const TableState& state, const PlanningModel& model) {
  const auto a = state.locate(pull.moved);
  const auto b = state.locate(pull.toward);
  if (!a || !b)
    return Result<void>::refused("pull: \"" + (a ? pull.toward : pull.moved) +
                                 "\" is not on the table");
  if (a->level != 0 || b->level != 0)
    return Result<void>::refused("pull: both items must stand on the table");
  const Result<Pull> planned = planPull(state, a->stack, b->stack, model);
  if (!planned) return Result<void>::refused(planned.reason);
  const Pull& p = *planned.value;
  if (!nearlyEqual(Vec3{p.displacement.x, p.displacement.y, 0.0},
                   Vec3{pull.displacement.x, pull.displacement.y, 0.0}) ||
      !nearlyEqual(p.start, pull.start) || !nearlyEqual(p.end, pull.end)) {
    return Result<void>::refused("pull of \"" + pull.moved +
                                 "\" does not end where the rule allows");
  }
  return Result<void>::success();
}

Result<void> stackAllowed(const StackMove& move, const TableState& state,
                          const PlanningModel& model) {
  const auto a = state.locate(move.moved);
  const auto b = state.locate(move.onto);
  if (!a || !b)
    return Result<void>::refused("stack: \"" + (a ? move.onto : move.moved) +
                                 "\" is not on the table");
  if (b->level + 1 != state.stack(b->stack).size()) {
    return Result<void>::refused("stack: \"" + move.onto + "\" is not the top of its stack");
  }
  const Result<StackMove> planned =
      planStack(state, *a, b->stack, rimAngleOf(state, *a, move.pick.point), model);
  if (!planned) return Result<void>::refused(planned.reason);
  if (!nearlyEqual(planned.value->pick, move.pick) ||
      !nearlyEqual(planned.value->place, move.place)) {
    return Result<void>::refused("stack of \"" + move.moved +
                                 "\" is not picked or placed where planned");
  }
  return Result<void>::success();
}

}  // namespace

Result<void> isAllowed(const Action& action, const TableState& state, const PlanningModel& model) {
  if (const auto* g = std::get_if<Grasp>(&action)) return graspAllowed(*g, state, model);
  if (const auto* p = std::get_if<Pull>(&action)) return pullAllowed(*p, state, model);
  if (const auto* s = std::get_if<StackMove>(&action)) return stackAllowed(*s, state, model);
  if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    if (Result<void> v = pullAllowed(pg->pull, state, model); !v) return v;
    const TableState after = applyNominal(state, Action{pg->pull});
    if (Result<void> v = graspAllowed(pg->grasp, after, model); !v) return v;
    const auto& t = pg->grasp.targets;
    const bool same = t.size() == 2 && ((t[0] == pg->pull.moved && t[1] == pg->pull.toward) ||
                                        (t[1] == pg->pull.moved && t[0] == pg->pull.toward));
    if (!same)
      return Result<void>::refused(
          "pull-grasp: the grasp must take the two stacks pulled together");
    return Result<void>::success();
  }
  const auto& sg = std::get<StackGrasp>(action);
  if (Result<void> v = stackAllowed(sg.stack, state, model); !v) return v;
  const TableState after = applyNominal(state, Action{sg.stack});
  if (Result<void> v = graspAllowed(sg.grasp, after, model); !v) return v;
  const auto moved = after.locate(sg.stack.moved);
  bool takes_it = false;
  for (const std::string& id : sg.grasp.targets) {
    const auto loc = after.locate(id);
    takes_it =
        takes_it || (loc && moved && loc->stack == moved->stack && loc->level <= moved->level);
  }
  if (!takes_it)
    return Result<void>::refused("stack-grasp: the grasp must take the stack just built");
  return Result<void>::success();
}

}  // namespace busboy
