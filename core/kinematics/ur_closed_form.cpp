#include "kinematics/ur_closed_form.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace busboy::ur_closed_form {
namespace {

// value within [-1, 1] (clamped when rounding took it just beyond), or nullopt when it is
// beyond by more than rounding. near_edge is set where the clamping or the edge itself makes
// the result sensitive to rounding.
std::optional<double> unitArgument(double value, bool& near_edge) {
  if (!std::isfinite(value) || std::abs(value) > 1.0 + kDomainSlack) return std::nullopt;
  near_edge = near_edge || std::abs(value) > 1.0 - 1e-12;
  return std::clamp(value, -1.0, 1.0);
}

// The length of (x, y): lengths of a few metres and cosines here, so std::hypot's guard against
// overflow is not needed and its cost (a fifth of a solve) is not paid.
double length(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace

Flange::Flange(const Eigen::Isometry3d& flange_in_base) {
  const auto& rotation = flange_in_base.linear();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = rotation(i, j);
    p[i] = flange_in_base.translation()[i];
  }
}

WristCentre wristCentre(const Lengths& l, const Flange& t) {
  WristCentre w;
  const double x = t.p[0] - l.d6 * t.r[0][2];
  const double y = t.p[1] - l.d6 * t.r[1][2];
  w.radial = length(x, y);
  w.reachable = w.radial >= std::abs(l.d4) && w.radial > 0.0;
  if (!w.reachable) return w;
  w.psi = std::atan2(y, x);
  w.cos_psi = x / w.radial;
  w.sin_psi = y / w.radial;
  w.cos_phi = std::clamp(l.d4 / w.radial, -1.0, 1.0);
  w.phi = std::acos(w.cos_phi);
  w.sin_phi = std::sqrt(std::max(0.0, 1.0 - w.cos_phi * w.cos_phi));
  return w;
}

Shoulder shoulder(const Lengths& l, const Flange& t, const WristCentre& w, int sign) {
  Shoulder s;
  s.q1 = w.psi + sign * w.phi + std::numbers::pi / 2.0;
  // cos and sin of psi + sign phi + pi/2 by the sum formulas: no trigonometric call.
  s.c1 = -(w.sin_psi * w.cos_phi + sign * w.cos_psi * w.sin_phi);
  s.s1 = w.cos_psi * w.cos_phi - sign * w.sin_psi * w.sin_phi;
  s.c5 = unitArgument((t.p[0] * s.s1 - t.p[1] * s.c1 - l.d4) / l.d6, s.near_edge);
  return s;
}

namespace {

// The planar part of a wrist stage: frame 4's origin, (s6 d5, c6 d5, -d6) in the flange frame,
// in frame 1 (x along (c1, s1) of the base, y along its z from d1), and the elbow's two-link
// problem to reach it.
void reachFrame4(const Lengths& l, const Flange& t, const Shoulder& s, double c6, double s6,
                 Wrist& w) {
  double origin[3];
  for (int i = 0; i < 3; ++i) {
    origin[i] = t.r[i][0] * s6 * l.d5 + t.r[i][1] * c6 * l.d5 - t.r[i][2] * l.d6 + t.p[i];
  }
  w.px = s.c1 * origin[0] + s.s1 * origin[1];
  w.py = origin[2] - l.d1;
  w.reach = length(w.px, w.py);
  w.toward = std::atan2(w.py, w.px);
  w.c3 = unitArgument((w.reach * w.reach - l.a2 * l.a2 - l.a3 * l.a3) / (2.0 * l.a2 * l.a3),
                      w.near_edge);
  if (!w.c3) return;
  // The elbow's sign flips q3 and the angle the forearm adds to q2: computed once, for +.
  w.q3 = std::acos(*w.c3);
  const double s3 = std::sqrt(std::max(0.0, 1.0 - *w.c3 * *w.c3));
  w.forearm = std::atan2(l.a3 * s3, l.a2 + l.a3 * *w.c3);
}

}  // namespace

Wrist wrist(const Lengths& l, const Flange& t, const Shoulder& s, int sign) {
  Wrist w;
  w.near_edge = s.near_edge;
  const double c5 = *s.c5;
  // The flange's x and y axes seen from frame 1 hold (s5 c6, s5 s6): |s5| from them stays exact
  // near the wrist singularity, where sqrt(1 - c5^2) would turn c5's rounding into 1e-8 rad.
  const double s5_c6 = t.r[0][0] * s.s1 - t.r[1][0] * s.c1;
  const double s5_s6 = -t.r[0][1] * s.s1 + t.r[1][1] * s.c1;
  const double s5 = sign * length(s5_c6, s5_s6);
  w.q5 = std::atan2(s5, c5);
  // At the wrist singularity (s5 = 0) joints 4 and 6 are aligned: any q6 works, 0 is kept.
  double c6 = 1.0;
  double s6 = 0.0;
  if (std::abs(s5) >= 1e-12) {
    c6 = s5_c6 / s5;
    s6 = s5_s6 / s5;
    w.q6 = std::atan2(s6, c6);
  }
  w.s5 = s5;
  if (std::abs(s5) < 1e-9) w.near_edge = true;
  // Frame 4's x axis, R (c5 c6, -c5 s6, -s5), at angle q2 + q3 + q4 about z_1.
  double x_axis[3];
  for (int i = 0; i < 3; ++i)
    x_axis[i] = t.r[i][0] * c5 * c6 - t.r[i][1] * c5 * s6 - t.r[i][2] * s5;
  w.q234 = std::atan2(x_axis[2], s.c1 * x_axis[0] + s.s1 * x_axis[1]);
  w.c6 = c6;
  w.s6 = s6;
  reachFrame4(l, t, s, c6, s6, w);
  return w;
}

Wrist flippedWrist(const Lengths& l, const Flange& t, const Shoulder& s, const Wrist& other) {
  Wrist w;
  // s5, c6 and s6 change sign: q5 -> -q5, q6 -> q6 + pi (0 kept at the singularity), and frame
  // 4's x axis turns over, q234 -> q234 + pi.
  const bool aligned = std::abs(other.s5) < 1e-12;
  w.s5 = -other.s5;
  w.near_edge = s.near_edge || std::abs(w.s5) < 1e-9;
  w.q5 = -other.q5;
  w.q6 = aligned ? 0.0 : other.q6 + std::numbers::pi;
  w.c6 = aligned ? 1.0 : -other.c6;
  w.s6 = aligned ? 0.0 : -other.s6;
  w.q234 = aligned ? other.q234 : other.q234 + std::numbers::pi;
  reachFrame4(l, t, s, w.c6, w.s6, w);
  return w;
}

Elbow elbow(const Wrist& w, int sign) {
  const double q3 = sign * w.q3;
  const double q2 = w.toward - sign * w.forearm;
  return Elbow{q2, q3, w.q234 - q2 - q3};
}

}  // namespace busboy::ur_closed_form
