#include "model/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/check.h"

namespace busboy {
namespace {

constexpr double kContactTolerance = 1e-9;

bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// Point inside (or on) a counter-clockwise convex polygon with at least 3 vertices.
bool insidePolygon(Vec2 p, const std::vector<Vec2>& hull) {
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i];
    const Vec2 b = hull[(i + 1) % hull.size()];
    if (cross(b - a, p - a) < 0.0) return false;
  }
  return true;
}

// Edges of a hull; a single point gives one degenerate edge, a segment one edge.
template <typename F>
void forEachEdge(const std::vector<Vec2>& hull, F&& f) {
  if (hull.size() == 1) {
    f(hull[0], hull[0]);
    return;
  }
  if (hull.size() == 2) {
    f(hull[0], hull[1]);
    return;
  }
  for (std::size_t i = 0; i < hull.size(); ++i) f(hull[i], hull[(i + 1) % hull.size()]);
}

bool hullsIntersect(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (const Vec2& p : a)
    if (insidePolygon(p, b)) return true;
  for (const Vec2& p : b)
    if (insidePolygon(p, a)) return true;
  bool crossing = false;
  forEachEdge(a, [&](Vec2 a0, Vec2 a1) {
    forEachEdge(
        b, [&](Vec2 b0, Vec2 b1) { crossing = crossing || segmentsIntersect(a0, a1, b0, b1); });
  });
  return crossing;
}

// Depth of overlap of two intersecting hulls by the separating-axis theorem: the smallest
// overlap of their projections over the edge normals of both.
double penetrationDepth(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = std::numeric_limits<double>::infinity();
  const auto try_axis = [&](Vec2 axis) {
    const double len = norm(axis);
    if (len <= 0.0) return;
    axis = (1.0 / len) * axis;
    double a_lo = std::numeric_limits<double>::infinity();
    double a_hi = -a_lo;
    double b_lo = a_lo;
    double b_hi = -a_lo;
    for (const Vec2& p : a) {
      a_lo = std::min(a_lo, dot(p, axis));
      a_hi = std::max(a_hi, dot(p, axis));
    }
    for (const Vec2& p : b) {
      b_lo = std::min(b_lo, dot(p, axis));
      b_hi = std::max(b_hi, dot(p, axis));
    }
    // The shortest push along this axis that separates the two projections.
    best = std::min(best, std::min(a_hi - b_lo, b_hi - a_lo));
  };
  forEachEdge(a, [&](Vec2 p0, Vec2 p1) { try_axis(perpendicular(p1 - p0)); });
  forEachEdge(b, [&](Vec2 p0, Vec2 p1) { try_axis(perpendicular(p1 - p0)); });
  return std::isfinite(best) ? std::max(best, 0.0) : 0.0;
}

// Distance between two hulls when apart, minus the penetration depth when they intersect.
double hullSignedDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // Two dish rims, the commonest pair: what the general case below comes to for two points.
  if (a.size() == 1 && b.size() == 1) return distance(a[0], b[0]);
  if (hullsIntersect(a, b)) return -penetrationDepth(a, b);
  double best = std::numeric_limits<double>::infinity();
  forEachEdge(b, [&](Vec2 b0, Vec2 b1) {
    for (const Vec2& p : a) best = std::min(best, distanceToSegment(p, b0, b1));
  });
  forEachEdge(a, [&](Vec2 a0, Vec2 a1) {
    for (const Vec2& p : b) best = std::min(best, distanceToSegment(p, a0, a1));
  });
  return best;
}

// The least lambda >= 0 at which lambda * v lies within r of c; +infinity when it never does.
double discEntry(Vec2 v, Vec2 c, double r) {
  const double cc = dot(c, c) - r * r;
  if (cc <= 0.0) return 0.0;
  const double vv = dot(v, v);
  const double cv = dot(c, v);
  const double disc = cv * cv - vv * cc;
  if (vv <= 0.0 || cv <= 0.0 || disc < 0.0) return std::numeric_limits<double>::infinity();
  // The nearer root, in the form that does not cancel: cc / (cv + sqrt(disc)).
  return cc / (cv + std::sqrt(disc));
}

// The least lambda >= 0 at which lambda * v lies in the band of half-width r along the segment
// from e0 to e1 (between the normals at its ends); +infinity when it never does.
double bandEntry(Vec2 v, Vec2 e0, Vec2 e1, double r) {
  const Vec2 d = e1 - e0;
  const double length = norm(d);
  if (length <= 0.0) return std::numeric_limits<double>::infinity();
  const Vec2 u = (1.0 / length) * d;
  const Vec2 n = perpendicular(u);
  // Liang-Barsky: lambda * v - e0 has the coordinate a + lambda * b in [lo, hi] along u, then n.
  double enter = 0.0;
  double leave = std::numeric_limits<double>::infinity();
  const auto clip = [&](double a, double b, double lo, double hi) {
    if (b == 0.0) {
      if (a < lo || a > hi) leave = -1.0;
      return;
    }
    const double t0 = (lo - a) / b;
    const double t1 = (hi - a) / b;
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  };
  clip(-dot(e0, u), dot(v, u), 0.0, length);
  clip(-dot(e0, n), dot(v, n), -r, r);
  return enter <= leave ? enter : std::numeric_limits<double>::infinity();
}

}  // namespace

double contactAlong(const Footprint& moving, const Footprint& fixed, Vec2 path, double within) {
  BUSBOY_CHECK(!moving.hull.empty() && !fixed.hull.empty(), "contact of an empty footprint");
  if (!(within >= 0.0)) {
    throw std::invalid_argument("contactAlong needs a distance of at least 0 m, not " +
                                std::to_string(within) + " m");
  }
  std::vector<Vec2> difference;
  difference.reserve(moving.hull.size() * fixed.hull.size());
  for (const Vec2& f : fixed.hull)
    for (const Vec2& m : moving.hull) difference.push_back(f - m);
  const std::vector<Vec2> k = convexHull(std::move(difference));
  const double r = within + moving.radius + fixed.radius;
  // Within reach of the polygon is within r of one of its edges (or of its one point), or
  // inside it; a line from outside reaches an edge's rounded band before the inside.
  double first = std::numeric_limits<double>::infinity();
  if (k.size() >= 3 && insidePolygon({0.0, 0.0}, k)) return 0.0;
  forEachEdge(k, [&](Vec2 e0, Vec2 e1) {
    first = std::min(
        {first, discEntry(path, e0, r), discEntry(path, e1, r), bandEntry(path, e0, e1, r)});
  });
  return first;
}

std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() <= 2) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    const Vec2 p = points[i];
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

Footprint discFootprint(Vec2 centre, double radius) { return Footprint{{centre}, radius}; }

Footprint itemFootprint(const Item& item, const TablewareDimensions& dims) {
  if (isDish(item.kind)) return discFootprint(item.centre(), dishDimensions(item, dims).rim_radius);
  // sin and cos of the project's own (stableDirection), so overlaps decided here come out the
  // same with every maths library, and generated scenes with them.
  const Vec2 axis = stableDirection(item.theta);
  const Vec2 along = 0.5 * dims.utensil.length * axis;
  const Vec2 across = 0.5 * dims.utensil.width * perpendicular(axis);
  const Vec2 c = item.centre();
  return Footprint{
      convexHull({c - along - across, c + along - across, c + along + across, c - along + across}),
      0.0};
}

Footprint sweep(const Footprint& footprint, Vec2 delta) {
  BUSBOY_CHECK(!footprint.hull.empty(), "cannot sweep an empty footprint");
  std::vector<Vec2> points = footprint.hull;
  for (const Vec2& p : footprint.hull) points.push_back(p + delta);
  return Footprint{convexHull(std::move(points)), footprint.radius};
}

double gap(const Footprint& a, const Footprint& b) {
  BUSBOY_CHECK(!a.hull.empty() && !b.hull.empty(), "gap of an empty footprint");
  return hullSignedDistance(a.hull, b.hull) - a.radius - b.radius;
}

bool overlaps(const Footprint& a, const Footprint& b) { return gap(a, b) < -kContactTolerance; }

double tableMargin(const Footprint& footprint, const TableSize& table) {
  double margin = std::numeric_limits<double>::infinity();
  for (const Vec2& p : footprint.hull) {
    margin = std::min({margin, 0.5 * table.x - p.x, p.x + 0.5 * table.x, 0.5 * table.y - p.y,
                       p.y + 0.5 * table.y});
  }
  return margin - footprint.radius;
}

}  // namespace busboy
