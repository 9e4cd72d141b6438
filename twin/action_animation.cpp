#include "action_animation.h"

#include <algorithm>

#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

std::vector<std::string> fromLevelUp(const TableState& state, const std::string& id) {
  std::vector<std::string> ids;
  const auto at = state.locate(id);
  if (!at) return ids;
  const Stack& s = state.stack(at->stack);
  for (std::size_t l = at->level; l < s.size(); ++l) ids.push_back(s.items[l].id);
  return ids;
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

const PlacedItem* find(const std::vector<PlacedItem>& items, const std::string& id) {
  for (const PlacedItem& p : items) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

}  // namespace

ActionAnimation::ActionAnimation(const CellMotion& motion, const Action& action,
                                 const MotionPlan& plan, const TableState& before,
                                 const StepOutcome& outcome, const CellParameters& cell)
    : motion_(motion),
      plan_(plan),
      before_(placeItems(before, cell.tableware)),
      pick_(kNone),
      place_(kNone),
      grasp_close_(kNone),
      grasp_release_(kNone),
      drag_(kNone) {
  const bool stacks =
      std::holds_alternative<StackMove>(action) || std::holds_alternative<StackGrasp>(action);
  double t = 0.0;
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    step_start_.push_back(t);
    t += plan_.steps[i].duration;
    const std::string& label = plan_.steps[i].label;
    if (label == "drag") drag_ = i;
    if (label == "close") (stacks && pick_ == kNone ? pick_ : grasp_close_) = i;
    if (label == "release") (stacks && place_ == kNone ? place_ : grasp_release_) = i;
  }
  // What each part of the action moves, read from the state it was planned in.
  if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    pulled_ = fromLevelUp(before, pg->pull.moved);
    pull_displacement_ = pg->pull.displacement;
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    pulled_ = fromLevelUp(before, p->moved);
    pull_displacement_ = p->displacement;
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    stacked_ = fromLevelUp(before, sg->stack.moved);
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    stacked_ = fromLevelUp(before, s->moved);
  }
  GraspTake take = whatTheGraspTakes(before, action);
  mid_ = placeItems(take.before_grasp, cell.tableware);
  lifted_ = std::move(take.lifted);
  // The end: the outcome's table, and what reached the bin lying in it, side by side.
  after_ = placeItems(outcome.state, cell.tableware);
  for (std::size_t k = 0; k < outcome.binned.size(); ++k) {
    const PlacedItem* was = find(before_, outcome.binned[k]);
    if (!was) continue;
    PlacedItem in_bin = *was;
    const double dx = (static_cast<double>(k % 3) - 1.0) * 0.08;
    const double dy = (static_cast<double>(k / 3 % 3) - 1.0) * 0.08;
    in_bin.pose.translation() =
        Eigen::Vector3d(cell.bin.centre.x + dx, cell.bin.centre.y + dy, 0.005);
    after_.push_back(in_bin);
  }
}

AnimationFrame ActionAnimation::at(double t) const {
  AnimationFrame frame;
  frame.joints = motion_.home();
  frame.gripper_width = motion_.gripper().stroke;
  t = std::clamp(t, 0.0, duration());
  if (plan_.steps.empty() || t >= duration()) {
    frame.joints = plan_.steps.empty() ? motion_.home() : plan_.steps.back().end;
    frame.items = after_;
    return frame;
  }
  // The step under way, and the joints and finger opening at t.
  std::size_t k = 0;
  while (k + 1 < plan_.steps.size() && step_start_[k + 1] <= t) ++k;
  const MotionStep& step = plan_.steps[k];
  const double local = t - step_start_[k];
  JointVector q = k > 0 ? plan_.steps[k - 1].end : motion_.home();
  double width = motion_.gripper().stroke;
  for (std::size_t i = 0; i < k; ++i) {
    if (const auto* g = std::get_if<GripperStroke>(&plan_.steps[i].motion)) width = g->to_width;
  }
  if (const auto* j = std::get_if<JointMove>(&step.motion)) q = j->at(local);
  if (const auto* l = std::get_if<LinearMove>(&step.motion)) q = l->at(local);
  if (const auto* g = std::get_if<GripperStroke>(&step.motion)) {
    const double s = g->duration > 0.0 ? std::clamp(local / g->duration, 0.0, 1.0) : 1.0;
    width = g->from_width + s * (g->to_width - g->from_width);
  }
  frame.joints = q;
  frame.gripper_width = width;
  // Items: riding with the tool between a close and its release, sliding during a drag; after
  // the pull or the stack part they stand where it put them.
  const Eigen::Isometry3d tool_now = toolPose(motion_.robot(), q);
  const auto between = [&](std::size_t from, std::size_t to) {
    return from != kNone && k > from && (to == kNone || k <= to);
  };
  const auto carried = [&](const PlacedItem& at_close, std::size_t close) {
    PlacedItem item = at_close;
    item.pose =
        tool_now * toolPose(motion_.robot(), plan_.steps[close].end).inverse() * at_close.pose;
    return item;
  };
  const bool first_part_done = (place_ != kNone && k > place_) || (drag_ != kNone && k > drag_);
  const std::vector<PlacedItem>& base = first_part_done ? mid_ : before_;
  for (const PlacedItem& item : base) {
    if (between(grasp_close_, grasp_release_) && contains(lifted_, item.id)) {
      frame.items.push_back(carried(item, grasp_close_));
    } else if (between(grasp_release_, kNone) && contains(lifted_, item.id)) {
      continue;  // released over the bin: the end frame shows it there
    } else if (between(pick_, place_) && contains(stacked_, item.id)) {
      frame.items.push_back(carried(item, pick_));
    } else if (drag_ != kNone && k == drag_ && contains(pulled_, item.id)) {
      PlacedItem sliding = item;
      const double s = std::clamp(local / std::max(step.duration, 1e-9), 0.0, 1.0);
      sliding.pose.translation() +=
          Eigen::Vector3d(s * pull_displacement_.x, s * pull_displacement_.y, 0.0);
      frame.items.push_back(std::move(sliding));
    } else {
      frame.items.push_back(item);
    }
  }
  return frame;
}

void ActionAnimation::apply(CellScene& scene, double t) const {
  const AnimationFrame frame = at(t);
  scene.setArm(frame.joints, frame.gripper_width);
  scene.setItems(frame.items);
}

}  // namespace busboy
