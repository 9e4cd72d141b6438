#include "kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/format.h"

namespace busboy {
namespace {

// acos/asin arguments this far beyond +-1 are rounding, not unreachability.
constexpr double kDomainSlack = 1e-9;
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

std::optional<double> clampedUnit(double value, bool& clamped) {
  if (!std::isfinite(value) || std::abs(value) > 1.0 + kDomainSlack) return std::nullopt;
  clamped = clamped || std::abs(value) > 1.0 - 1e-12;
  return std::clamp(value, -1.0, 1.0);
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

}  // namespace

IkResult inverseKinematics(const RobotModel& model, const Eigen::Isometry3d& tool_in_table) {
  IkResult result;
  const UrParameters& p = model.parameters();
  const double d4 = p.d[3];
  const double d6 = p.d[5];
  const double a2 = p.a[1];
  const double a3 = p.a[2];
  // The flange in the base frame.
  const Eigen::Isometry3d t06 =
      model.baseInTable().inverse() * tool_in_table * model.flangeToTool().inverse();
  const Eigen::Matrix4d t = t06.matrix();
  const Eigen::Vector4d p05 = t * Eigen::Vector4d(0.0, 0.0, -d6, 1.0);
  const double radial = std::hypot(p05.x(), p05.y());
  if (radial < std::abs(d4)) {
    result.reason = "unreachable: the wrist would have to be within " + formatMetres(std::abs(d4)) +
                    " of the base axis (it is " + formatMetres(radial) + " from it)";
    return result;
  }
  const double psi = std::atan2(p05.y(), p05.x());
  const double phi = std::acos(std::clamp(d4 / radial, -1.0, 1.0));
  const Eigen::Isometry3d t60 = t06.inverse();
  const Eigen::Vector3d x60 = t60.linear().col(0);
  const Eigen::Vector3d y60 = t60.linear().col(1);
  bool any_wrist = false;
  bool any_elbow = false;
  double worst_reach = 0.0;
  for (const int shoulder : {1, -1}) {
    const double theta1 = psi + shoulder * phi + std::numbers::pi / 2.0;
    const double c1 = std::cos(theta1);
    const double s1 = std::sin(theta1);
    // The closed form is exact away from the edges of acos's domain and the wrist singularity;
    // solutions found there are checked against the target by forward kinematics.
    bool near_edge = false;
    const auto c5 = clampedUnit((t(0, 3) * s1 - t(1, 3) * c1 - d4) / d6, near_edge);
    if (!c5) continue;
    any_wrist = true;
    for (const int wrist : {1, -1}) {
      const double theta5 = wrist * std::acos(*c5);
      const double s5 = std::sin(theta5);
      // At the wrist singularity (s5 = 0) joints 4 and 6 are aligned: any theta6 works, 0 is kept.
      const double theta6 = std::abs(s5) < 1e-12 ? 0.0
                                                 : std::atan2((-x60.y() * s1 + y60.y() * c1) / s5,
                                                              (x60.x() * s1 - y60.x() * c1) / s5);
      const Eigen::Isometry3d t01 = model.jointTransform(0, theta1);
      const Eigen::Isometry3d t45 = model.jointTransform(4, theta5);
      const Eigen::Isometry3d t56 = model.jointTransform(5, theta6);
      const Eigen::Isometry3d t14 =
          t01.inverse(Eigen::Isometry) * t06 * (t45 * t56).inverse(Eigen::Isometry);
      // Joints 2, 3 and 4 are parallel: in frame 1 the wrist's position is a planar two-link
      // problem in x and y (z holds the constant offset d4).
      const double px = t14.translation().x();
      const double py = t14.translation().y();
      const double reach = std::hypot(px, py);
      bool near_elbow_edge = near_edge || std::abs(s5) < 1e-9;
      const auto c3 =
          clampedUnit((reach * reach - a2 * a2 - a3 * a3) / (2.0 * a2 * a3), near_elbow_edge);
      if (!c3) {
        worst_reach = std::max(worst_reach, reach);
        continue;
      }
      any_elbow = true;
      for (const int elbow : {1, -1}) {
        const double theta3 = elbow * std::acos(*c3);
        const double theta2 =
            std::atan2(py, px) - std::atan2(a3 * std::sin(theta3), a2 + a3 * std::cos(theta3));
        const Eigen::Isometry3d t12 = model.jointTransform(1, theta2);
        const Eigen::Isometry3d t23 = model.jointTransform(2, theta3);
        const Eigen::Isometry3d t34 = (t12 * t23).inverse(Eigen::Isometry) * t14;
        const double theta4 = std::atan2(t34.linear()(1, 0), t34.linear()(0, 0));
        JointVector q{wrap(theta1), wrap(theta2), wrap(theta3),
                      wrap(theta4), wrap(theta5), wrap(theta6)};
        // Wrapped angles nearest zero; a turn away only where the limits exclude them.
        const auto limited = model.withinLimits(q) ? std::optional<JointVector>(q)
                                                   : intoLimits(model, q, JointVector{});
        if (!limited || (near_elbow_edge && !reproduces(model, *limited, tool_in_table))) continue;
        const bool duplicate =
            std::any_of(result.solutions.begin(), result.solutions.end(),
                        [&](const JointVector& s) { return sameSolution(s, *limited); });
        if (!duplicate) {
          result.solutions.push_back(*limited);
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
                      formatMetres(std::abs(a2) + std::abs(a3)) + ")";
    } else {
      result.reason = "unreachable: every solution breaks a joint limit";
    }
  }
  return result;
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
