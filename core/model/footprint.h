// Footprints: the region an item covers on the table seen from above, and the region an item
// sweeps when it is dragged. Each is a convex polygon (possibly a single point or a segment)
// grown by a radius, so discs, rectangles and their sweeps share one distance routine.
#pragma once

#include <vector>

#include "model/cell_parameters.h"
#include "model/tableware.h"

namespace busboy {

struct Footprint {
  std::vector<Vec2> hull;  // convex, counter-clockwise, no repeated points; 1 point is a disc
  double radius = 0.0;     // Minkowski growth of the hull, metres
};

// Disc of the rim for cups and bowls, the 0.17 x 0.018 rectangle along theta for utensils.
Footprint itemFootprint(const Item& item, const TablewareDimensions& dims);
Footprint discFootprint(Vec2 centre, double radius);
// The region covered while the footprint translates by delta (no rotation).
Footprint sweep(const Footprint& footprint, Vec2 delta);
// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped.
std::vector<Vec2> convexHull(std::vector<Vec2> points);

// Separation between two footprints in metres: positive when apart, zero when touching,
// negative when they overlap (minus the penetration depth along the best separating axis).
double gap(const Footprint& a, const Footprint& b);
// The least lambda >= 0 at which `moving`, translated by lambda * path (metres, table frame),
// comes within `within` (>= 0, metres; less is std::invalid_argument) of `fixed`: 0 when it
// already is, +infinity when it never does. In closed form: `moving` is within reach of `fixed`
// where lambda * path lies within `within` plus both radii of the hulls' Minkowski difference,
// a convex polygon whose rounded edges a straight line enters once.
double contactAlong(const Footprint& moving, const Footprint& fixed, Vec2 path, double within);
// Overlap beyond a 1e-9 m contact tolerance, so exactly touching items do not overlap.
bool overlaps(const Footprint& a, const Footprint& b);
// Signed margin to the table's edges: >= 0 when the whole footprint lies on the table.
double tableMargin(const Footprint& footprint, const TableSize& table);

}  // namespace busboy
