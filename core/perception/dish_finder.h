// Cups, bowls and stacks of them, found from their rims in the table-frame height map.
//
// A rim is the one part of a dish that is always seen from above and stands highest in its
// neighbourhood, so the finder takes the height map's local maxima above any utensil ("lip
// cells") and runs a circle Hough transform on them for each dish model of the catalogue. The
// radius each model votes with is its rim's (less half the wall), known in metres and the same
// everywhere on the table: the height map is a top-down orthographic view, so there is no
// perspective to correct and no rim parallax (a rim at the table's edge votes where it is, not
// where its image falls). Peaks are refined by a least-squares circle through their lip cells.
//
// A stack shows its top dish of each model: dishes of one model nest rim under rim, so a stack of
// n bowls shows one bowl rim, n - 1 nesting rises higher. Rings at one centre are grouped into a
// stack whose composition (wider models below, narrower above: radii never grow upwards) is the
// one whose predicted lip heights (model/stack_geometry.h) match the rims' measured heights best.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "model/cell_parameters.h"
#include "model/tableware.h"
#include "perception/height_map.h"

namespace busboy {

struct DishFinderParameters {
  // m: no utensil reaches this, every dish lip does. A catalogue with a dish lower than 0.06 m
  // lowers it to 3/4 of that dish's height (a plate-like bowl).
  double lip_min_height = 0.045;
  double lip_band = 0.003;          // m: a lip cell is within this of its neighbourhood's highest
  int lip_window = 5;               // cells: that neighbourhood, square
  double lip_drop = 0.008;          // m: a lip cell stands this far above the lowest of it
  double min_support = 0.45;        // Hough peak: share of the ring's cells that are lip cells
  double refine_band = 0.004;       // m from the voted circle: the lip cells the fit uses
  double radius_tolerance = 0.006;  // m between a fitted rim and the model's
  double concentric = 0.012;        // m between ring centres of one stack
  int max_per_kind = 4;             // dishes of one model in a stack, at most
};

struct DishRing {
  DishModel dish{};
  Eigen::Vector2d centre{0.0, 0.0};  // table frame, m
  double radius = 0.0;               // fitted rim radius, m
  double lip_height = 0.0;           // median height of its lip cells above the table, m
  double coverage = 0.0;             // share of 10-degree sectors its lip cells fill, 0..1
  std::vector<int> cells;            // indices (row * columns + column) of its lip cells
};

struct DishStack {
  Eigen::Vector2d centre{0.0, 0.0};  // table frame, m: the top ring's centre
  std::vector<DishModel> dishes;     // bottom to top
  std::vector<DishRing> rings;       // the rings seen, outermost first
  double height_error = 0.0;         // m: largest |predicted - measured| lip height of its rings
  double confidence = 0.0;           // 0..1
};

// Every rim ring of a cup or a bowl of the catalogue, strongest first, no two sharing most of
// their lip cells.
std::vector<DishRing> findDishRings(const HeightMap& map, const TablewareDimensions& dims,
                                    const DishFinderParameters& parameters = {});

// Rings grouped into stacks and each stack's composition decided.
std::vector<DishStack> groupDishStacks(const std::vector<DishRing>& rings,
                                       const TablewareDimensions& dims,
                                       const DishFinderParameters& parameters = {});

// The height (m) the top view of a dish stack shows at distance r (m) from its centre: the
// highest of its dishes' surfaces (floor, inner wall, lip), or 0 outside its rims; the bottom
// dish stands on the table.
double dishStackSurface(const std::vector<DishModel>& dishes, double r,
                        const TablewareDimensions& dims);

}  // namespace busboy
