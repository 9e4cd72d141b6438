#include "kinematics/moves.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kinematics/inverse_kinematics.h"

namespace busboy {
namespace {

// Checkpoints along a movel at which inverse kinematics is solved: at least both ends, one per
// `spacing` of the path and one per 0.05 rad of the tool's turn (a turn in place needs them too).
std::size_t checkpointCount(double length, double angle, double spacing) {
  const double steps = std::max(length / spacing, angle / 0.05);
  return std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(steps)) + 1);
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - s) * a.translation() + s * b.translation();
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  out.linear() = qa.slerp(s, qb).toRotationMatrix();
  return out;
}

JointVector lerp(const JointVector& a, const JointVector& b, double s) {
  JointVector out{};
  for (std::size_t i = 0; i < kArmJoints; ++i) out[i] = a[i] + s * (b[i] - a[i]);
  return out;
}

double leadingDistance(const JointVector& from, const JointVector& to) {
  double lead = 0.0;
  for (std::size_t i = 0; i < kArmJoints; ++i) lead = std::max(lead, std::abs(to[i] - from[i]));
  return lead;
}

}  // namespace

double jointMoveSpeed(const RobotModel& model, const MotionLimits& limits) {
  const JointVector& limit = model.parameters().max_speed;
  return std::min(limits.joint_speed, *std::min_element(limit.begin(), limit.end()));
}

JointMove::JointMove(const RobotModel& model, const JointVector& from, const JointVector& to,
                     const MotionLimits& limits)
    : from_(from),
      to_(to),
      profile_(leadingDistance(from, to), limits.joint_acceleration,
               jointMoveSpeed(model, limits)) {}

JointVector JointMove::at(double t) const {
  const double lead = profile_.distance();
  const double s = lead > 0.0 ? profile_.positionAt(t) / lead : 1.0;
  return lerp(from_, to_, s);
}

LinearMove::LinearMove(Eigen::Isometry3d start, Eigen::Isometry3d end, Trapezoid translation,
                       double duration)
    : start_(std::move(start)),
      end_(std::move(end)),
      translation_(translation),
      duration_(duration) {}

Result<LinearMove> LinearMove::plan(const RobotModel& model, const JointVector& from,
                                    const Eigen::Isometry3d& to, const MotionLimits& limits,
                                    double checkpoint_spacing) {
  // Stay in the configuration the move starts in; at a singular start, follow the nearest.
  return planFrom(model, from, toolPose(model, from), branchOf(model, from), to, limits,
                  checkpoint_spacing);
}

Result<LinearMove> LinearMove::plan(const RobotModel& model, const JointVector& from,
                                    const Eigen::Isometry3d& from_pose, const IkBranch& branch,
                                    const Eigen::Isometry3d& to, const MotionLimits& limits,
                                    double checkpoint_spacing) {
  return planFrom(model, from, from_pose, branch, to, limits, checkpoint_spacing);
}

Result<LinearMove> LinearMove::planFrom(const RobotModel& model, const JointVector& from,
                                        const Eigen::Isometry3d& start,
                                        const std::optional<IkBranch>& branch,
                                        const Eigen::Isometry3d& to, const MotionLimits& limits,
                                        double checkpoint_spacing) {
  const double length = (to.translation() - start.translation()).norm();
  const double angle = Eigen::AngleAxisd(start.linear().transpose() * to.linear()).angle();
  const Trapezoid translation(length, limits.linear_acceleration, limits.linear_speed);
  // A change of orientation is paced like a joint move, so a pure rotation still takes time.
  const Trapezoid rotation(angle, limits.joint_acceleration, limits.joint_speed);
  LinearMove move(start, to, translation, std::max(translation.duration(), rotation.duration()));
  const std::size_t n = checkpointCount(length, angle, std::max(checkpoint_spacing, 1e-4));
  move.samples_.reserve(n);
  move.samples_.push_back(from);
  for (std::size_t k = 1; k < n; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(n - 1);
    const Eigen::Isometry3d pose = interpolate(start, to, s);
    const auto next =
        branch ? solveInBranch(model, pose, *branch, move.samples_.back())
               : nearestSolution(model, inverseKinematics(model, pose), move.samples_.back());
    // A jump of more than a quarter turn between neighbouring checkpoints is a singularity.
    if (!next || leadingDistance(*next, move.samples_.back()) > 0.5 * std::numbers::pi) {
      std::string why =
          !next ? inverseKinematics(model, pose).reason : "the line passes through a singularity";
      if (why.empty()) why = "no joint solution along the line";
      return Result<LinearMove>::refused(std::move(why));
    }
    move.samples_.push_back(*next);
  }
  return Result<LinearMove>::success(std::move(move));
}

double LinearMove::fractionAt(double t) const {
  if (duration_ <= 0.0) return 1.0;
  if (translation_.distance() > 0.0 && translation_.duration() >= duration_) {
    return translation_.positionAt(t) / translation_.distance();
  }
  return std::clamp(t / duration_, 0.0, 1.0);
}

Eigen::Isometry3d LinearMove::poseAt(double t) const {
  return interpolate(start_, end_, fractionAt(t));
}

JointVector LinearMove::at(double t) const {
  const double s = fractionAt(t) * static_cast<double>(samples_.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(s), samples_.size() - 2);
  return lerp(samples_[k], samples_[k + 1], s - static_cast<double>(k));
}

}  // namespace busboy
