// The closed-form inverse kinematics of a UR arm in plain arithmetic, stage by stage, so that a
// caller solves all eight branches with the shared stages computed once, or one branch alone.
// The arm has the UR form (alpha = pi/2, 0, 0, pi/2, -pi/2, 0; a1 = a4 = a5 = a6 = 0;
// d2 = d3 = 0: what urFormDeviations checks of a URDF), standard DH, metres and radians.
//
// The derivation, with T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) and the flange pose (R, p) in
// the base frame:
//  - The wrist centre p05 = p - d6 R z lies d4 off the plane of joints 2-4, which contains the
//    base's z axis: q1 = atan2(p05) +- acos(d4 / |p05_xy|) + pi/2 (the shoulder's sign).
//  - In frame 1, the flange's position along z_1 is d4 + d6 cos q5, which gives cos q5; its x and
//    y axes' components along z_1 are (s5 c6, -s5 s6), which give |sin q5| (signed by the
//    wrist's sign) and q6 (any q6 when sin q5 = 0).
//  - Frame 4's origin is where (s6 d5, c6 d5, -d6) of the flange frame lands; in frame 1 its x
//    and y are a planar two-link arm of lengths a2 and a3: q3 = +-acos(...) (the elbow's sign),
//    q2 from the two atan2s.
//  - Joints 2-4 are parallel, so frame 4's x axis in frame 1, R01^T R (c5 c6, -c5 s6, -s5),
//    is at angle q2 + q3 + q4 about z_1.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "kinematics/ur_parameters.h"

namespace busboy::ur_closed_form {

// The lengths the closed form uses, m.
struct Lengths {
  double d1, d4, d5, d6, a2, a3;
  explicit Lengths(const UrParameters& p)
      : d1(p.d[0]), d4(p.d[3]), d5(p.d[4]), d6(p.d[5]), a2(p.a[1]), a3(p.a[2]) {}
};

// The flange in the base frame: rotation r[row][column] and position p (m).
struct Flange {
  double r[3][3];
  double p[3];
  explicit Flange(const Eigen::Isometry3d& flange_in_base);
};

// acos and asin arguments up to this far beyond +-1 are rounding, not unreachability.
inline constexpr double kDomainSlack = 1e-9;

// Joint 1 from the wrist centre; everything of one shoulder sign that later stages need.
struct Shoulder {
  double q1 = 0.0, c1 = 1.0, s1 = 0.0;
  std::optional<double> c5;  // cos q5; nullopt when no wrist orientation fits
  bool near_edge = false;    // an argument of acos was clamped to +-1
};

// The wrist centre's distance from the base's z axis (m) must be at least |d4|. The result is
// shared by both shoulder signs.
struct WristCentre {
  bool reachable = false;  // radial >= |d4| (and not on the axis): the rest is set only then
  double radial = 0.0;     // m
  double psi = 0.0, phi = 0.0, cos_psi = 1.0, sin_psi = 0.0, cos_phi = 1.0, sin_phi = 0.0;
};
WristCentre wristCentre(const Lengths& l, const Flange& t);

Shoulder shoulder(const Lengths& l, const Flange& t, const WristCentre& w, int sign);

// Joints 5 and 6, and the planar problem of joints 2-4 they leave, for one wrist sign.
struct Wrist {
  double q5 = 0.0, q6 = 0.0;
  double s5 = 0.0, c6 = 1.0, s6 = 0.0;  // sin q5, cos q6, sin q6
  double q234 = 0.0;                    // q2 + q3 + q4
  double px = 0.0, py = 0.0;            // frame 4's origin in frame 1, m
  double reach = 0.0;                   // its distance from frame 1's origin, m
  double toward = 0.0;                  // its direction from there, atan2(py, px)
  std::optional<double> c3;             // cos q3; nullopt when out of reach
  double q3 = 0.0;                      // acos(c3), the elbow's + solution
  double forearm = 0.0;                 // what the forearm adds to q2's direction, for +
  bool near_edge = false;               // clamped, or at the wrist singularity
};
Wrist wrist(const Lengths& l, const Flange& t, const Shoulder& s, int sign);
// The other wrist sign from `other`'s orientation part (its q5, q6 and q2 + q3 + q4 follow by
// symmetry, with no trigonometry); the planar part is solved anew.
Wrist flippedWrist(const Lengths& l, const Flange& t, const Shoulder& s, const Wrist& other);

// Joints 2, 3 and 4 for one elbow sign; w.c3 must hold a value. Unwrapped angles.
struct Elbow {
  double q2, q3, q4;
};
Elbow elbow(const Wrist& w, int sign);

}  // namespace busboy::ur_closed_form
