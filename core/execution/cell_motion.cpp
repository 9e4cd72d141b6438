#include "execution/cell_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/format.h"
#include "execution/move_memo.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/trapezoid.h"
#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

Eigen::Isometry3d toolAt(const Vec3& p, double theta, double z) {
  return topDownToolPose(Eigen::Vector3d(p.x, p.y, z), theta);
}

// Appends moves to a plan, tracking the joints and the finger opening; after the first step that
// cannot be reached it records why and ignores the rest.
// With a memo (CellMotion::time) it only times the moves, and takes a move it has timed
// before from the memo.
class Sequencer {
 public:
  explicit Sequencer(const CellMotion& motion, MoveMemo* memo = nullptr)
      : motion_(motion),
        memo_(memo),
        q_(motion.home()),
        pose_(motion.binDropPose()),
        width_(motion.gripper().stroke) {}

  void moveJ(const std::string& label, const Eigen::Isometry3d& target) {
    if (problem_) return;
    if (memo_ != nullptr) {
      return timedMove(
          memo_->recall(MoveKey('J', q_, Eigen::Isometry3d::Identity(), target),
                        [&] {
                          const auto next =
                              solveInBranch(motion_.robot(), target, motion_.branch(), q_);
                          if (!next) return MoveOutcome{false, 0.0, {}, unreachable(label, target)};
                          return MoveOutcome{
                              true,
                              JointMove(motion_.robot(), q_, *next, motion_.limits()).duration(),
                              *next,
                              {}};
                        }),
          target);
    }
    const auto next = solveInBranch(motion_.robot(), target, motion_.branch(), q_);
    if (!next) return fail(unreachable(label, target));
    moveJTo(label, *next);
    pose_ = target;
  }

  void moveJTo(const std::string& label, const JointVector& target) {
    if (problem_) return;
    JointMove move(motion_.robot(), q_, target, motion_.limits());
    pose_ = target == motion_.home() ? motion_.binDropPose() : toolPose(motion_.robot(), target);
    if (memo_ != nullptr) return timed(move.duration(), target);
    add(label, move.duration(), move, target);
  }

  void moveL(const std::string& label, const Eigen::Isometry3d& target) {
    if (problem_) return;
    // Every joint vector here was solved in the cell's configuration, for the pose last moved
    // to: the line starts from there without solving for it again.
    const auto plan = [&] {
      return LinearMove::plan(motion_.robot(), q_, pose_, motion_.branch(), target,
                              motion_.limits(), motion_.checkpointSpacing());
    };
    if (memo_ != nullptr) {
      return timedMove(
          memo_->recall(MoveKey('L', q_, pose_, target),
                        [&] {
                          const Result<LinearMove> move = plan();
                          return move ? MoveOutcome{true, move->duration(), move->to(), {}}
                                      : MoveOutcome{false, 0.0, {}, label + ": " + move.reason};
                        }),
          target);
    }
    Result<LinearMove> move = plan();
    if (!move) return fail(label + ": " + move.reason);
    const JointVector end = move->to();
    const double duration = move->duration();
    add(label, duration, std::move(*move), end);
    pose_ = target;
  }

  void gripper(const std::string& label, double to_width, bool grasps = false) {
    if (problem_) return;
    const GripperStroke stroke{width_, to_width, motion_.gripperSeconds(width_, to_width), false,
                               grasps};
    width_ = to_width;
    if (memo_ != nullptr) return timed(stroke.duration, q_);
    add(label, stroke.duration, stroke, q_);
  }

  // Fingers set while the arm travels to the next point: a step of no time of its own.
  void presetGripper(double width) {
    if (problem_ || std::abs(width - width_) < 1e-12) return;
    const GripperStroke stroke{width_, width, 0.0, true, false};
    width_ = width;
    if (memo_ != nullptr) return;
    add("set fingers", 0.0, stroke, q_);
  }
  void binTrip() { ++plan_.bin_trips; }
  Result<MotionPlan> take() {
    if (problem_) return Result<MotionPlan>::refused(std::move(*problem_));
    return Result<MotionPlan>::success(std::move(plan_));
  }

 private:
  void fail(std::string why) { problem_ = std::move(why); }
  std::string unreachable(const std::string& label, const Eigen::Isometry3d& target) const {
    const Eigen::Vector3d p = target.translation();
    const std::string reason = inverseKinematics(motion_.robot(), target).reason;
    return label + ": " + (reason.empty() ? "unreachable in the arm's configuration" : reason) +
           " (tool at " + formatPoint(p.x(), p.y(), p.z()) + ")";
  }
  // A step of a timed-only plan: its time and where it ends, no trajectory.
  void timed(double duration, const JointVector& end) {
    plan_.duration += duration;
    q_ = end;
  }
  // A remembered arm move to `target`, or the reason it cannot be made.
  void timedMove(const MoveOutcome& move, const Eigen::Isometry3d& target) {
    if (!move.reached) return fail(move.reason);
    timed(move.duration, move.end);
    pose_ = target;
  }

  template <typename M>
  void add(const std::string& label, double duration, M motion, const JointVector& end) {
    plan_.steps.push_back(MotionStep{label, std::move(motion), duration, end});
    plan_.duration += duration;
    q_ = end;
  }

  const CellMotion& motion_;
  MoveMemo* memo_;
  JointVector q_;
  Eigen::Isometry3d pose_;  // the tool pose at q_, table frame, as last commanded
  double width_;
  MotionPlan plan_;
  std::optional<std::string> problem_;  // the first step that cannot be reached
};

// The finger opening once the jaws have closed on what they grasp.
double closedWidth(const TableState& state, const Grasp& grasp, const PlanningModel& model) {
  const TablewareDimensions& dims = model.cell.tableware;
  double width = 0.0;
  for (const std::string& id : grasp.targets) {
    const auto loc = state.locate(id);
    if (!loc) continue;
    const Stack& s = state.stack(loc->stack);
    const Item& lowest = s.items[loc->level];
    if (!isDish(lowest.kind)) {
      width += dims.utensil.thickness;
      continue;
    }
    for (std::size_t level = loc->level; level < s.size(); ++level) {
      if (isDish(s.items[level].kind)) width += 2.0 * dishDimensions(s.items[level], dims).wall;
    }
  }
  if (grasp.targets.size() == 2) {
    const auto a = state.locate(grasp.targets[0]);
    const auto b = state.locate(grasp.targets[1]);
    if (a && b) width += multiGraspGeometry(state, *a, *b, model).lateral_distance;
  }
  return std::min(width, model.cell.gripper.max_opening);
}

void graspSteps(Sequencer& seq, const Grasp& g, const TableState& state, const CellMotion& motion,
                const PlanningModel& model) {
  const MotionClearances& c = motion.clearances();
  seq.presetGripper(motion.gripper().stroke);
  seq.moveJ("approach", toolAt(g.pose.point, g.pose.theta, g.pose.point.z + c.approach_height));
  seq.moveL("descend", toolAt(g.pose.point, g.pose.theta, g.pose.point.z));
  seq.gripper("close", closedWidth(state, g, model), true);
  seq.moveL("lift", toolAt(g.pose.point, g.pose.theta, g.pose.point.z + c.approach_height));
  seq.moveJTo("to bin", motion.home());
  seq.gripper("release", motion.gripper().stroke);
  seq.binTrip();
}

void pullSteps(Sequencer& seq, const Pull& p, const TableState& state, const CellMotion& motion,
               const PlanningModel& model) {
  const MotionClearances& c = motion.clearances();
  const auto loc = state.locate(p.moved);
  const bool caging = loc && state.item(*loc).kind == Kind::Utensil;
  // Internal pull with the jaws closed; a cage open a little wider than the utensil.
  seq.presetGripper(caging ? model.cell.tableware.utensil.width + 0.02 : 0.0);
  seq.moveJ("approach", toolAt(p.start, p.theta_start, p.start.z + c.approach_height));
  seq.moveL("descend", toolAt(p.start, p.theta_start, p.start.z));
  seq.moveL("drag", toolAt(p.end, p.theta_end, p.end.z));
  seq.moveL("lift", toolAt(p.end, p.theta_end, p.end.z + c.approach_height));
}

void stackSteps(Sequencer& seq, const StackMove& s, const TableState& state,
                const CellMotion& motion, const PlanningModel& model) {
  const MotionClearances& c = motion.clearances();
  const double transfer_z = std::max(s.pick.point.z, s.place.z) + c.approach_height;
  seq.presetGripper(motion.gripper().stroke);
  seq.moveJ("approach", toolAt(s.pick.point, s.pick.theta, s.pick.point.z + c.approach_height));
  seq.moveL("descend", toolAt(s.pick.point, s.pick.theta, s.pick.point.z));
  const Grasp pick{{s.moved}, s.pick};
  seq.gripper("close", closedWidth(state, pick, model), true);
  seq.moveL("lift", toolAt(s.pick.point, s.pick.theta, transfer_z));
  seq.moveJ("carry", toolAt(s.place, s.theta_place, transfer_z));
  seq.moveL("place", toolAt(s.place, s.theta_place, s.place.z));
  seq.gripper("release", motion.gripper().stroke);
  seq.moveL("retreat", toolAt(s.place, s.theta_place, transfer_z));
}

// See CellMotion::homeLegSeconds.
double leastHomeLeg(const RobotModel& robot, const CellParameters& cell, const MotionLimits& limits,
                    const Eigen::Vector3d& bin_drop) {
  const double m = CellMotion::kTableReachMargin;
  const double dx = std::max(std::abs(bin_drop.x()) - (cell.table.x / 2.0 + m), 0.0);
  const double dy = std::max(std::abs(bin_drop.y()) - (cell.table.y / 2.0 + m), 0.0);
  const double travel = std::hypot(dx, dy);
  const UrParameters& ur = robot.parameters();
  double lever = 0.0;  // the sum of the six r
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    double after = robot.toolOffset();
    for (std::size_t k = j; k < kArmJoints; ++k) after += std::abs(ur.d[k]) + std::abs(ur.a[k]);
    lever += after;
  }
  return Trapezoid(travel / lever, limits.joint_acceleration, jointMoveSpeed(robot, limits))
      .duration();
}

}  // namespace

Workspace workspaceOf(const CellParameters& cell, double margin) {
  const double bin_x = cell.bin.opening_x / 2.0;
  const double bin_y = cell.bin.opening_y / 2.0;
  Workspace w;
  w.x_min = std::min(-cell.table.x / 2.0, cell.bin.centre.x - bin_x) - margin;
  w.x_max = std::max(cell.table.x / 2.0, cell.bin.centre.x + bin_x) + margin;
  w.y_min = std::min(-cell.table.y / 2.0, cell.bin.centre.y - bin_y) - margin;
  w.y_max = std::max(cell.table.y / 2.0, cell.bin.centre.y + bin_y) + margin;
  w.z_min = 0.0;
  w.z_max = cell.camera_height - margin;
  return w;
}

CellMotion::CellMotion(RobotModel robot, const CellParameters& cell, MotionLimits limits,
                       GripperTiming gripper, MotionClearances clearances,
                       double checkpoint_spacing)
    : robot_(std::move(robot)),
      planning_(makePlanningModel(cell)),
      limits_(limits),
      gripper_(gripper),
      clearances_(clearances),
      spacing_(checkpoint_spacing),
      workspace_(workspaceOf(cell)),
      bin_drop_(topDownToolPose(
          Eigen::Vector3d(cell.bin.centre.x, cell.bin.centre.y, clearances.bin_drop_height), 0.0)),
      memo_(std::make_shared<MoveMemo>()) {
  // Home: the bin pose with the elbow up, the usual way to work over a table, and of the two
  // shoulder sides the one whose shoulder offset points away from the table, so the upper arm
  // stays out of the camera's view of the table.
  const IkResult ik = inverseKinematics(robot_, bin_drop_);
  if (!ik.reachable())
    throw std::invalid_argument("the bin drop pose is unreachable: " + ik.reason);
  double best_elbow = -std::numeric_limits<double>::infinity();
  std::vector<double> elbow(ik.solutions.size());
  std::vector<double> toward_table(ik.solutions.size());
  for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
    KinematicsData data;
    forwardKinematics(robot_, data, ik.solutions[i]);
    elbow[i] = data.frames[2].translation().z();
    toward_table[i] = data.frames[1].linear().col(2).y();  // the shoulder axis's pointing into +y
    best_elbow = std::max(best_elbow, elbow[i]);
  }
  double best_side = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
    if (elbow[i] < best_elbow - 0.01 || toward_table[i] >= best_side) continue;
    best_side = toward_table[i];
    home_ = ik.solutions[i];
    branch_ = ik.branches[i];
  }
  home_leg_s_ = leastHomeLeg(robot_, cell, limits_, bin_drop_.translation());
}

double CellMotion::gripperSeconds(double from_width, double to_width) const {
  return std::abs(to_width - from_width) / gripper_.speed + gripper_.settle_s;
}

double CellMotion::leastDuration(ActionKind kind) const {
  // Every such move spans approach_height or more, up to rounding in its length; a trapezoid
  // takes longer the longer its way.
  const double straight = Trapezoid(std::max(clearances_.approach_height - 1e-9, 0.0),
                                    limits_.linear_acceleration, limits_.linear_speed)
                              .duration();
  // A close ends at a width of at most max_opening, and the release opens from it to the stroke.
  const double stroke =
      std::max(gripper_.stroke - planning_.cell.gripper.max_opening, 0.0) / gripper_.speed +
      gripper_.settle_s;
  const double grasp = 2.0 * straight + 2.0 * stroke;  // descend, close, lift, release
  const double pull = 2.0 * straight;                  // descend, lift
  const double stack = 4.0 * straight + 2.0 * stroke;  // descend, close, lift, place, release,
                                                       // retreat
  // Every action leaves home and comes back to it once.
  const double legs = 2.0 * home_leg_s_;
  switch (kind) {
    case ActionKind::Grasp: return legs + grasp;
    case ActionKind::Pull: return legs + pull;
    case ActionKind::Stack: return legs + stack;
    case ActionKind::PullGrasp: return legs + pull + grasp;
    case ActionKind::StackGrasp: return legs + stack + grasp;
  }
  return 0.0;
}

Result<MotionPlan> CellMotion::expand(const Action& action, const TableState& before) const {
  return sequence(action, before, nullptr);
}

Result<MotionTiming> CellMotion::time(const Action& action, const TableState& before) const {
  Result<MotionPlan> plan = sequence(action, before, memo_.get());
  if (!plan) return Result<MotionTiming>::refused(std::move(plan.reason));
  return Result<MotionTiming>::success(MotionTiming{plan->duration, plan->bin_trips});
}

Result<MotionPlan> CellMotion::sequence(const Action& action, const TableState& before,
                                        MoveMemo* memo) const {
  Sequencer seq(*this, memo);
  if (const auto* g = std::get_if<Grasp>(&action)) {
    graspSteps(seq, *g, before, *this, planning_);
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    pullSteps(seq, *p, before, *this, planning_);
    seq.presetGripper(gripper_.stroke);  // every action starts and ends with the fingers open
    seq.moveJTo("home", home_);
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    stackSteps(seq, *s, before, *this, planning_);
    seq.moveJTo("home", home_);
  } else if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    pullSteps(seq, pg->pull, before, *this, planning_);
    graspSteps(seq, pg->grasp, applyNominal(before, Action{pg->pull}), *this, planning_);
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    stackSteps(seq, sg->stack, before, *this, planning_);
    graspSteps(seq, sg->grasp, applyNominal(before, Action{sg->stack}), *this, planning_);
  }
  return seq.take();
}

}  // namespace busboy
