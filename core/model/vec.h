// Small value types for points and directions in the table frame: origin at the centre of the
// table top, x along the 0.78 m side, y along the 0.61 m side away from the robot, z up. Metres.
#pragma once

#include <algorithm>
#include <cmath>

namespace busboy {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt is correctly rounded by IEEE 754, unlike hypot, so distances agree on every machine.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
// Unit vector at angle theta (radians) from the x axis.
inline Vec2 direction(double theta) { return {std::cos(theta), std::sin(theta)}; }
inline Vec2 perpendicular(Vec2 a) { return {-a.y, a.x}; }
// Distance from p to the segment from a to b (to the point a when b == a).
inline double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0) return distance(p, a);
  return distance(p, a + std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) * ab);
}

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend bool operator==(const Vec3& a, const Vec3& b) = default;
};

inline Vec2 planar(const Vec3& p) { return {p.x, p.y}; }

// direction(theta) computed with + and * only (range reduction and series), so the result is the
// same on every machine; used wherever a generated scene's geometry is decided.
Vec2 stableDirection(double theta);

// Wraps an angle to (-pi, pi].
double wrapAngle(double theta);
// Wraps the orientation of an undirected axis (a utensil, a gripper's closing line) to [0, pi).
double wrapAxisAngle(double theta);

}  // namespace busboy
