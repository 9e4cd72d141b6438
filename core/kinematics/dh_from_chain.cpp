#include "kinematics/dh_from_chain.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <numbers>
#include <sstream>

#include "model/vec.h"

namespace busboy {
namespace {

// |z_{k-1} x z_k| below which two axes count as parallel, and a normal as of zero length.
constexpr double kParallel = 1e-9;

double signedAngle(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   const Eigen::Vector3d& about) {
  return std::atan2(from.cross(to).dot(about), from.dot(to));
}

Eigen::Vector3d projectOnto(const Eigen::Vector3d& p, const Eigen::Vector3d& point,
                            const Eigen::Vector3d& direction) {
  return point + (p - point).dot(direction) * direction;
}

// A unit vector perpendicular to `z`.
Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper =
      std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return z.cross(helper).cross(z).normalized();
}

std::string number(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(6) << value;
  return out.str();
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

}  // namespace

DhChain dhFromAxes(const std::array<AxisLine, kArmJoints>& axes, const Eigen::Vector3d& base_point,
                   const Eigen::Isometry3d& flange) {
  DhChain chain;
  std::array<Eigen::Vector3d, kArmJoints + 1> o;
  std::array<Eigen::Vector3d, kArmJoints + 1> x;
  std::array<Eigen::Vector3d, kArmJoints + 1> z;
  for (std::size_t k = 0; k < kArmJoints; ++k) z[k] = axes[k].direction.normalized();
  o[0] = projectOnto(base_point, axes[0].point, z[0]);
  for (std::size_t k = 1; k < kArmJoints; ++k) {
    // Frame k: on axis k+1, its x along the common normal from axis k (through o_{k-1}).
    const Eigen::Vector3d& p = axes[k].point;
    const Eigen::Vector3d n = z[k - 1].cross(z[k]);
    Eigen::Vector3d c1;  // the normal's foot on axis k
    Eigen::Vector3d c2;  // and on axis k+1
    Eigen::Vector3d normal;
    if (n.norm() < kParallel) {
      c1 = o[k - 1];
      c2 = projectOnto(o[k - 1], p, z[k]);
      const Eigen::Vector3d v = c2 - c1;
      normal = v.norm() > kParallel ? Eigen::Vector3d(v.normalized())
                                    : (k > 1 ? x[k - 1] : anyPerpendicular(z[k]));
    } else {
      const Eigen::Vector3d w0 = o[k - 1] - p;
      const double b = z[k - 1].dot(z[k]);
      const double dd = z[k - 1].dot(w0);
      const double e = z[k].dot(w0);
      const double denominator = 1.0 - b * b;
      c1 = o[k - 1] + ((b * e - dd) / denominator) * z[k - 1];
      c2 = p + ((e - b * dd) / denominator) * z[k];
      normal = n.normalized();
    }
    // Of the normal's two senses, the one nearer frame k-1's x (the smaller zero offset); frame
    // 1 has no predecessor yet and takes z_0 x z_1, so alpha_1 is in (0, pi).
    if (k > 1 && normal.dot(x[k - 1]) < 0.0) normal = -normal;
    x[k] = normal;
    o[k] = c2;
    chain.d[k - 1] = (c1 - o[k - 1]).dot(z[k - 1]);
    chain.a[k - 1] = (c2 - c1).dot(x[k]);
    chain.alpha[k - 1] = signedAngle(z[k - 1], z[k], x[k]);
    chain.theta[k - 1] = k > 1 ? signedAngle(x[k - 1], x[k], z[k - 1]) : 0.0;
  }
  // Frame 0 takes frame 1's x, so joint 1 has no zero offset.
  x[0] = (x[1] - x[1].dot(z[0]) * z[0]).normalized();
  chain.base.linear().col(0) = x[0];
  chain.base.linear().col(1) = z[0].cross(x[0]);
  chain.base.linear().col(2) = z[0];
  chain.base.translation() = o[0];

  // Frame 6 is the end frame itself.
  const std::size_t last = kArmJoints - 1;
  z[kArmJoints] = flange.linear().col(2);
  x[kArmJoints] = flange.linear().col(0);
  const Eigen::Vector3d rel = flange.translation() - o[last];
  chain.d[last] = rel.dot(z[last]);
  chain.a[last] = rel.dot(x[kArmJoints]);
  chain.alpha[last] = signedAngle(z[last], z[kArmJoints], x[kArmJoints]);
  chain.theta[last] = signedAngle(x[last], x[kArmJoints], z[last]);
  chain.flange_tilt = std::atan2(z[last].cross(z[kArmJoints]).norm(), z[last].dot(z[kArmJoints]));
  chain.flange_off_axis = (rel - chain.d[last] * z[last]).norm();
  const double residual = (rel - chain.d[last] * z[last] - chain.a[last] * x[kArmJoints]).norm();
  chain.flange_misfit = std::max(residual, std::abs(x[kArmJoints].dot(z[last])));
  return chain;
}

std::vector<std::string> urFormDeviations(const DhChain& chain,
                                          const std::array<std::string, kArmJoints>& joints,
                                          const std::string& flange_link, double tolerance) {
  constexpr JointVector kUrAlpha{std::numbers::pi / 2.0,  0.0, 0.0, std::numbers::pi / 2.0,
                                 -std::numbers::pi / 2.0, 0.0};
  const std::string flange = "link " + quoted(flange_link);
  std::vector<std::string> out;
  for (std::size_t i = 0; i + 1 < kArmJoints; ++i) {
    // Link i+1, from the axis of joints[i] to the axis of joints[i+1].
    const std::string from = quoted(joints[i]);
    const std::string to = quoted(joints[i + 1]);
    if (std::abs(wrapAngle(chain.alpha[i] - kUrAlpha[i])) > tolerance) {
      out.push_back("the axis of " + to + " is turned " + number(chain.alpha[i]) +
                    " rad from the axis of " + from + " (a UR's: " + number(kUrAlpha[i]) + ")");
    }
    const bool intersecting = i == 0 || i == 3 || i == 4;
    if (intersecting && std::abs(chain.a[i]) > tolerance) {
      out.push_back("the axes of " + from + " and " + to + " pass " + number(std::abs(chain.a[i])) +
                    " m apart (a UR's intersect)");
    }
    if ((i == 1 || i == 2) && std::abs(chain.d[i]) > tolerance) {
      out.push_back("the axis of " + to + " is offset " + number(chain.d[i]) +
                    " m along the axis of " + from + " (a UR's: 0)");
    }
    if (std::abs(wrapAngle(chain.theta[i])) > tolerance) {
      out.push_back("the zero of joint " + from + " is " + number(chain.theta[i]) +
                    " rad from a UR's (set by the origins of " + from + " and " + to + ")");
    }
  }
  const std::string wrist3 = quoted(joints[kArmJoints - 1]);
  if (chain.flange_tilt > tolerance) {
    out.push_back(flange + ": its z axis makes " + number(chain.flange_tilt) +
                  " rad with the axis of " + wrist3 + " (a UR's flange: 0)");
  } else if (chain.flange_off_axis > tolerance) {
    out.push_back(flange + ": its origin lies " + number(chain.flange_off_axis) +
                  " m off the axis of " + wrist3);
  } else if (std::abs(wrapAngle(chain.theta[kArmJoints - 1])) > tolerance) {
    out.push_back("the zero of joint " + wrist3 + " is " + number(chain.theta[kArmJoints - 1]) +
                  " rad from a UR's (set by the origins of " + wrist3 + " and " + flange + ")");
  }
  return out;
}

}  // namespace busboy
