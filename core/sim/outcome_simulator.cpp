#include "sim/outcome_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

std::vector<std::string> idsFrom(const Stack& stack, std::size_t level) {
  std::vector<std::string> ids;
  for (std::size_t i = level; i < stack.items.size(); ++i) ids.push_back(stack.items[i].id);
  return ids;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// The lowest level at or above `level` whose lips the jaws can all clamp.
std::size_t reachLevel(const Stack& stack, std::size_t level, const PlanningModel& model) {
  std::size_t k = level;
  while (k + 1 < stack.size() &&
         lipSpread(stack, k, model.cell.tableware) > model.rules.jaw_height + 1e-12) {
    ++k;
  }
  return k;
}

// Whether `stack` (at index `self`, or a new stack when self is npos) is on the table and clear
// of every other stack.
bool placeable(const TableState& state, const Stack& stack, std::size_t self,
               const TablewareDimensions& dims) {
  const auto prints = stackFootprints(stack, dims);
  for (const Footprint& f : prints) {
    if (tableMargin(f, state.table()) < 0.0) return false;
  }
  for (std::size_t k = 0; k < state.stacks().size(); ++k) {
    if (k == self) continue;
    if (stackGap(prints, stackFootprints(state.stack(k), dims)) < -1e-9) return false;
  }
  return true;
}

Stack translated(Stack stack, Vec2 delta, double rotation = 0.0) {
  for (Item& it : stack.items) {
    it.x += delta.x;
    it.y += delta.y;
    if (it.kind == Kind::Utensil) it.theta = wrapAxisAngle(it.theta + rotation);
  }
  return stack;
}

}  // namespace

OutcomeSimulator::OutcomeSimulator(const PlanningModel& model, const NoiseModel& noise)
    : model_(model), noise_(noise) {}

double OutcomeSimulator::graspFailureProbability(const Stack& stack, std::size_t level) const {
  const double ratio = lipSpread(stack, level, model_.cell.tableware) / model_.rules.jaw_height;
  const double p =
      noise_.grasp_failure_base +
      noise_.grasp_failure_spread * std::pow(std::max(ratio, 0.0), noise_.grasp_failure_exponent);
  return std::clamp(p, 0.0, 1.0);
}

double OutcomeSimulator::stackPlacementTolerance(const Item& moved, const Item& target) const {
  const TablewareDimensions& dims = model_.cell.tableware;
  if (!isDish(target.kind)) return dims.utensil.width;
  return dishDimensions(target, dims).rim_radius -
         (isDish(moved.kind) ? dishDimensions(moved, dims).base_radius : 0.5 * dims.utensil.width);
}

StepOutcome OutcomeSimulator::apply(const TableState& truth, const Action& action, Rng& rng) const {
  StepOutcome out{truth, {}, {}, {}, {}, 0, {}};
  if (const auto* g = std::get_if<Grasp>(&action)) {
    grasp(*g, out, rng);
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    pull(*p, out, rng);
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    stack(*s, out, rng);
  } else if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    pull(pg->pull, out, rng);
    grasp(pg->grasp, out, rng);
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    stack(sg->stack, out, rng);
    grasp(sg->grasp, out, rng);
  }
  // An item that ended in the bin or off the table has not merely moved.
  std::erase_if(out.moved, [&](const std::string& id) { return !out.state.locate(id); });
  return out;
}

void OutcomeSimulator::grasp(const Grasp& g, StepOutcome& out, Rng& rng) const {
  out.trips = 1;  // the arm goes to the bin whether or not it holds anything
  std::vector<ItemLocation> units;
  std::vector<std::string> unit_ids;
  for (const std::string& id : g.targets) {
    units.push_back(requireLocation(out.state, id));
    unit_ids.push_back(id);
  }
  // The plan assumed the two units within reach of one closing; after a noisy pull they may not
  // be. The jaws then close on the unit nearer the grasp centre only.
  if (units.size() == 2) {
    const double lateral =
        multiGraspGeometry(out.state, units[0], units[1], model_).lateral_distance;
    if (!(lateral < model_.rules.grasp_opening)) {
      const Vec2 centre = planar(g.pose.point);
      const std::size_t far = distance(unitCentre(out.state, units[0]), centre) >
                                      distance(unitCentre(out.state, units[1]), centre)
                                  ? 0
                                  : 1;
      append(out.left_behind, idsFrom(out.state.stack(units[far].stack), units[far].level));
      out.events.push_back("multi-grasp: \"" + unit_ids[far] + "\" was out of reach of the jaws");
      units.erase(units.begin() + static_cast<std::ptrdiff_t>(far));
      unit_ids.erase(unit_ids.begin() + static_cast<std::ptrdiff_t>(far));
    }
  }
  // Decide each unit's fate first, then remove by id (removal shifts stack indices).
  std::vector<std::string> lift_ids;
  for (std::size_t u = 0; u < units.size(); ++u) {
    const Stack& stack = out.state.stack(units[u].stack);
    std::size_t k = reachLevel(stack, units[u].level, model_);
    while (k > 0 && rng.bernoulli(noise_.carry_along)) {
      --k;
      out.events.push_back("grasp: \"" + stack.items[k].id +
                           "\" came along with the item above it");
    }
    if (k > units[u].level) {
      // Only what neither the jaws nor the carry-along took stays behind.
      for (std::size_t level = units[u].level; level < k; ++level) {
        out.left_behind.push_back(stack.items[level].id);
      }
      out.events.push_back("grasp: the jaws could not reach down to \"" + unit_ids[u] + "\"");
    }
    double p_fail = graspFailureProbability(stack, k);
    if (units.size() == 1 && stack.items[k].kind == Kind::Utensil) p_fail += noise_.utensil_slip;
    const std::vector<std::string> ids = idsFrom(stack, k);
    if (rng.bernoulli(p_fail)) {
      if (rng.bernoulli(noise_.drop_share)) {
        append(out.dropped, ids);
        lift_ids.push_back(stack.items[k].id);  // leaves the table, but not into the bin
        out.events.push_back("grasp: \"" + stack.items[k].id +
                             "\" fell off the workspace in transit");
      } else {
        append(out.left_behind, ids);
        out.events.push_back("grasp: \"" + stack.items[k].id + "\" slipped from the jaws");
      }
      continue;
    }
    lift_ids.push_back(stack.items[k].id);
  }
  // One unit of a multi-object grasp may slip out.
  if (units.size() == 2 && lift_ids.size() == 2 && rng.bernoulli(noise_.multi_grasp_slip)) {
    const std::size_t which = rng.below(2);
    const ItemLocation loc = *out.state.locate(lift_ids[which]);
    const std::vector<std::string> ids = idsFrom(out.state.stack(loc.stack), loc.level);
    if (rng.bernoulli(noise_.drop_share)) {
      append(out.dropped, ids);
      out.events.push_back("multi-grasp: \"" + lift_ids[which] +
                           "\" slipped out and fell off the workspace");
    } else {
      append(out.left_behind, ids);
      out.events.push_back("multi-grasp: \"" + lift_ids[which] + "\" slipped out before the lift");
      lift_ids.erase(lift_ids.begin() + static_cast<std::ptrdiff_t>(which));
    }
  }
  for (const std::string& id : lift_ids) {
    const auto loc = out.state.locate(id);
    if (!loc) continue;
    for (const Item& it : out.state.takeFrom(*loc)) {
      if (std::find(out.dropped.begin(), out.dropped.end(), it.id) == out.dropped.end()) {
        out.binned.push_back(it.id);
      }
    }
  }
}

void OutcomeSimulator::pull(const Pull& p, StepOutcome& out, Rng& rng) const {
  const ItemLocation loc = requireLocation(out.state, p.moved);
  if (loc.level != 0) throw std::invalid_argument("pull: \"" + p.moved + "\" is not on the table");
  Vec2 displacement = p.displacement;
  const double length = norm(displacement);
  const Vec2 along = length > 0.0 ? (1.0 / length) * displacement : Vec2{1.0, 0.0};
  displacement = displacement + rng.normal(0.0, noise_.pull_end_sigma) * along +
                 rng.normal(0.0, noise_.pull_end_sigma) * perpendicular(along);
  const double rotation = rng.normal(0.0, noise_.pull_rotation_sigma);
  const Stack original = out.state.stack(loc.stack);
  const auto fits_at = [&](double lambda) {
    return placeable(out.state, translated(original, lambda * displacement, lambda * rotation),
                     loc.stack, model_.cell.tableware);
  };
  // The dragged stack stops where it meets something (or the table's edge would be passed).
  double lambda = 1.0;
  if (!fits_at(1.0)) {
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits_at(mid) ? lo : hi) = mid;
    }
    lambda = lo;
    out.events.push_back("pull: \"" + p.moved + "\" stopped against an obstacle");
  }
  // Moved in place, so the stack keeps its index exactly as in the nominal outcome.
  Stack moved = translated(original, lambda * displacement, lambda * rotation);
  append(out.moved, idsFrom(moved, 0));
  out.state.replaceStack(loc.stack, std::move(moved));
}

void OutcomeSimulator::stack(const StackMove& s, StepOutcome& out, Rng& rng) const {
  const TablewareDimensions& dims = model_.cell.tableware;
  const ItemLocation requested = requireLocation(out.state, s.moved);
  const ItemLocation onto = requireLocation(out.state, s.onto);
  if (requested.stack == onto.stack) {
    throw std::invalid_argument("stack: \"" + s.moved + "\" is already in the stack of \"" +
                                s.onto + "\"");
  }
  const Stack& source = out.state.stack(requested.stack);
  const std::size_t k = reachLevel(source, requested.level, model_);
  const ItemLocation moved{requested.stack, k};
  const Item lowest = source.items[k];
  double p_fail = graspFailureProbability(source, k);
  if (lowest.kind == Kind::Utensil) p_fail += noise_.utensil_slip;
  if (rng.bernoulli(p_fail)) {
    out.events.push_back("stack: \"" + lowest.id + "\" slipped from the jaws before the lift");
    return;
  }
  const Item target = out.state.stack(onto.stack).top();
  const Vec2 error{rng.normal(0.0, noise_.stack_placement_sigma),
                   rng.normal(0.0, noise_.stack_placement_sigma)};
  const double tolerance = stackPlacementTolerance(lowest, target);
  const bool stable = stackingRadius(lowest, dims) <= stackingRadius(target, dims);
  if (stable && norm(error) <= tolerance) {
    Stack merged = stackedResult(out.state, moved, onto.stack);
    const std::size_t keep = out.state.stack(onto.stack).size();
    const std::string target_id = target.id;
    out.state.takeFrom(moved);
    const ItemLocation at = requireLocation(out.state, target_id);
    std::vector<Item> placed(merged.items.begin() + static_cast<std::ptrdiff_t>(keep),
                             merged.items.end());
    for (const Item& it : placed) out.moved.push_back(it.id);
    out.state.placeOnTop(at.stack, std::move(placed));
    return;
  }
  // A miss: the unit lands upright on the table beside the target, or falls off it.
  Stack group{
      std::vector<Item>(source.items.begin() + static_cast<std::ptrdiff_t>(k), source.items.end())};
  const Vec2 target_centre = target.centre();
  const double reach =
      stackOuterRadius(out.state.stack(onto.stack), dims) +
      (isDish(lowest.kind) ? dishDimensions(lowest, dims).rim_radius : 0.5 * dims.utensil.length);
  TableState without = out.state;
  without.takeFrom(moved);
  const double heading = norm(error) > 0.0 ? std::atan2(error.y, error.x) : 0.0;
  for (const double extra : {0.003, 0.02, 0.05}) {
    for (int step = 0; step < 12; ++step) {
      const double offset =
          (step % 2 == 0 ? 1.0 : -1.0) * ((step + 1) / 2) * (std::numbers::pi / 6.0);
      const Vec2 spot = target_centre + (reach + extra) * direction(heading + offset);
      const Stack landed = translated(group, spot - lowest.centre());
      if (placeable(without, landed, static_cast<std::size_t>(-1), dims)) {
        without.addStack(landed.items);
        out.state = std::move(without);
        append(out.moved, idsFrom(landed, 0));
        out.events.push_back("stack: \"" + lowest.id + "\" missed \"" + target.id +
                             "\" and landed beside it");
        return;
      }
    }
  }
  out.state = std::move(without);
  append(out.dropped, idsFrom(group, 0));
  out.events.push_back("stack: \"" + lowest.id + "\" missed \"" + target.id +
                       "\" and fell off the workspace");
}

}  // namespace busboy
