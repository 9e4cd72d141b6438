#include "kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/format.h"
#include "kinematics/ur_closed_form.h"

namespace busboy {
namespace {

// A candidate must reproduce the target this closely to count as a solution.
constexpr double kVerifyPosition = 1e-7;
constexpr double kVerifyRotation = 1e-7;

// To (-pi, pi]. The closed form's angles are within a few turns, so subtraction beats fmod.
double wrap(double angle) {
  if (!std::isfinite(angle)) return angle;
  while (angle > std::numbers::pi) angle -= 2.0 * std::numbers::pi;
  while (angle <= -std::numbers::pi) angle += 2.0 * std::numbers::pi;
  return angle;
}

bool reproduces(const RobotModel& model, const JointVector& q, const Eigen::Isometry3d& target) {
  const Eigen::Isometry3d pose = toolPose(model, q);
  const double dp = (pose.translation() - target.translation()).norm();
  const double dr = Eigen::AngleAxisd(pose.linear().transpose() * target.linear()).angle();
  return dp <= kVerifyPosition && dr <= kVerifyRotation;
}

bool sameSolution(const JointVector& a, const JointVector& b) {
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (d > 1e-9 && std::abs(d - 2.0 * std::numbers::pi) > 1e-9 &&
        std::abs(d - 4.0 * std::numbers::pi) > 1e-9)
      return false;
  }
  return true;
}

// The variant of each angle (q, q - 2 pi, q + 2 pi) inside the limits nearest `reference`.
std::optional<JointVector> intoLimits(const RobotModel& model, const JointVector& q,
                                      const JointVector& reference) {
  const UrParameters& p = model.parameters();
  JointVector out{};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    double best = std::numeric_limits<double>::quiet_NaN();
    for (const double v : {q[i], q[i] - 2.0 * std::numbers::pi, q[i] + 2.0 * std::numbers::pi}) {
      if (v < p.lower[i] || v > p.upper[i]) continue;
      if (std::isnan(best) || std::abs(v - reference[i]) < std::abs(best - reference[i])) best = v;
    }
    if (std::isnan(best)) return std::nullopt;
    out[i] = best;
  }
  return out;
}

// The flange in the base frame, for the closed form.
ur_closed_form::Flange flangeInBase(const RobotModel& model,
                                    const Eigen::Isometry3d& tool_in_table) {
  return ur_closed_form::Flange(model.tableInBase() * tool_in_table * model.toolToFlange());
}

// One branch's joints into `q`, wrapped and moved into the limits (a turn variant nearest
// `reference` where the wrapped angle is outside them); false when no variant is within the
// limits or, near an edge of the closed form, when they do not reproduce the target. (An out
// parameter, not an optional: the copies of an optional were a fifth of a whole solve.)
bool branchSolution(const RobotModel& model, const ur_closed_form::Shoulder& s,
                    const ur_closed_form::Wrist& w, const ur_closed_form::Elbow& e,
                    const Eigen::Isometry3d& tool_in_table, const JointVector& reference,
                    JointVector& q) {
  q = {wrap(s.q1), wrap(e.q2), wrap(e.q3), wrap(e.q4), wrap(w.q5), wrap(w.q6)};
  if (!model.withinLimits(q)) {
    const auto limited = intoLimits(model, q, reference);
    if (!limited) return false;
    q = *limited;
  }
  return !w.near_edge || reproduces(model, q, tool_in_table);
}

}  // namespace

IkResult inverseKinematics(const RobotModel& model, const Eigen::Isometry3d& tool_in_table) {
  namespace cf = ur_closed_form;
  IkResult result;
  const cf::Lengths lengths(model.parameters());
  const cf::Flange flange = flangeInBase(model, tool_in_table);
  const cf::WristCentre centre = cf::wristCentre(lengths, flange);
  if (!centre.reachable) {
    result.reason = "unreachable: the wrist would have to be within " +
                    formatMetres(std::abs(lengths.d4)) + " of the base axis (it is " +
                    formatMetres(centre.radial) + " from it)";
    return result;
  }
  result.solutions.reserve(8);
  result.branches.reserve(8);
  bool any_wrist = false;
  bool any_elbow = false;
  double worst_reach = 0.0;
  for (const int shoulder : {1, -1}) {
    const cf::Shoulder s = cf::shoulder(lengths, flange, centre, shoulder);
    if (!s.c5) continue;
    any_wrist = true;
    const cf::Wrist first = cf::wrist(lengths, flange, s, 1);
    for (const int wrist : {1, -1}) {
      const cf::Wrist w = wrist == 1 ? first : cf::flippedWrist(lengths, flange, s, first);
      if (!w.c3) {
        worst_reach = std::max(worst_reach, w.reach);
        continue;
      }
      any_elbow = true;
      for (const int elbow : {1, -1}) {
        JointVector q;
        if (!branchSolution(model, s, w, cf::elbow(w, elbow), tool_in_table, JointVector{}, q))
          continue;
        const bool duplicate =
            std::any_of(result.solutions.begin(), result.solutions.end(),
                        [&](const JointVector& other) { return sameSolution(other, q); });
        if (!duplicate) {
          result.solutions.push_back(q);
          result.branches.push_back(IkBranch{shoulder, wrist, elbow});
        }
      }
    }
  }
  if (result.solutions.empty()) {
    if (!any_wrist) {
      result.reason = "unreachable: no wrist orientation gives this tool pose";
    } else if (!any_elbow) {
      result.reason = "unreachable: out of the arm's reach (shoulder to wrist " +
                      formatMetres(worst_reach) + ", at most " +
                      formatMetres(std::abs(lengths.a2) + std::abs(lengths.a3)) + ")";
    } else {
      result.reason = "unreachable: every solution breaks a joint limit";
    }
  }
  return result;
}

std::optional<JointVector> solveInBranch(const RobotModel& model,
                                         const Eigen::Isometry3d& tool_in_table,
                                         const IkBranch& branch, const JointVector& current) {
  namespace cf = ur_closed_form;
  const cf::Lengths lengths(model.parameters());
  const cf::Flange flange = flangeInBase(model, tool_in_table);
  const cf::WristCentre centre = cf::wristCentre(lengths, flange);
  if (!centre.reachable) return std::nullopt;
  const cf::Shoulder s = cf::shoulder(lengths, flange, centre, branch.shoulder);
  if (!s.c5) return std::nullopt;
  const cf::Wrist w = cf::wrist(lengths, flange, s, branch.wrist);
  if (!w.c3) return std::nullopt;
  JointVector q;
  if (!branchSolution(model, s, w, cf::elbow(w, branch.elbow), tool_in_table, current, q))
    return std::nullopt;
  return intoLimits(model, q, current);
}

std::optional<IkBranch> branchOf(const RobotModel& model, const JointVector& q) {
  const IkResult ik = inverseKinematics(model, toolPose(model, q));
  for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
    bool same = true;
    for (std::size_t j = 0; j < kArmJoints; ++j)
      same = same && std::abs(wrap(ik.solutions[i][j] - q[j])) < 1e-6;
    if (same) return ik.branches[i];
  }
  return std::nullopt;
}

std::optional<JointVector> solutionInBranch(const RobotModel& model, const IkResult& ik,
                                            const IkBranch& branch, const JointVector& current) {
  for (std::size_t i = 0; i < ik.solutions.size(); ++i) {
    if (ik.branches[i] == branch) return intoLimits(model, ik.solutions[i], current);
  }
  return std::nullopt;
}

std::vector<JointVector> turnVariants(const RobotModel& model, const JointVector& q) {
  const UrParameters& p = model.parameters();
  std::vector<JointVector> variants{JointVector{}};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    std::vector<JointVector> next;
    for (const double v : {q[i], q[i] - 2.0 * std::numbers::pi, q[i] + 2.0 * std::numbers::pi}) {
      if (v < p.lower[i] || v > p.upper[i]) continue;
      for (JointVector partial : variants) {
        partial[i] = v;
        next.push_back(partial);
      }
    }
    variants = std::move(next);
  }
  return variants;
}

std::optional<JointVector> nearestSolution(const RobotModel& model, const IkResult& ik,
                                           const JointVector& current) {
  std::optional<JointVector> best;
  double best_max = std::numeric_limits<double>::infinity();
  double best_sum = best_max;
  for (const JointVector& s : ik.solutions) {
    const auto candidate = intoLimits(model, s, current);
    if (!candidate) continue;
    double worst = 0.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < kArmJoints; ++i) {
      const double delta = std::abs((*candidate)[i] - current[i]);
      worst = std::max(worst, delta);
      sum += delta;
    }
    if (worst < best_max - 1e-12 || (worst <= best_max + 1e-12 && sum < best_sum)) {
      best_max = worst;
      best_sum = sum;
      best = candidate;
    }
  }
  return best;
}

}  // namespace busboy
