// Forks and spoons in the table-frame height map: the line through a utensil's long axis.
//
// Free utensils are peeled off a set of cells one at a time: the line (angle and offset) that
// a utensil-wide window covers most cells of, refined by the principal axis of those cells and
// cut to its longest run along the axis (a run may bridge another utensil crossing it). Lying in
// a dish, a utensil is centred on it, so its line goes through the dish's centre and only its
// angle is searched, on the cells that stand above the dish's own surface.
//
// Fork or spoon: the utensil's width along its axis is compared with the two shapes' (the
// project's tableware models: the spoon's waist before its bowl, the fork's full-width neck
// and tines), both ways round; the closer shape wins.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "model/tableware.h"
#include "perception/height_map.h"

namespace busboy {

struct UtensilFinderParameters {
  double min_height = 0.004;       // m above the table: an object (the detector sets its own)
  double max_height = 0.03;        // m above the table: higher is no free utensil
  double core_half_width = 0.004;  // m: within this of the axis every utensil is solid
  double crossing_half_length =
      0.015;                         // m: the middle of a utensil in a dish, left out of its shape
  double window_half_width = 0.009;  // m: half the window a line is searched with
  double inlier_half_width = 0.011;  // m: cells this close to the line are the utensil's
  double max_gap = 0.03;             // m along the axis a run may bridge (any, where it is hidden)
  double max_length = 0.22;          // m: no utensil is longer (cutlery runs from 0.15 to 0.21)
  double middle_half_length = 0.03;  // m about the centre: its arch's top
  double min_crossing_angle = 0.14;  // radians between two utensils lying in one dish
  double min_bottom_share =
      0.2;  // of a two-deep pair's cells the bottom one shows, to get its own axis
  double max_pair_spread =
      0.1;                   // radians either axis of a two-deep pair may lie off their common one
  double min_length = 0.08;  // m: a free utensil shows at least this much
  double reach = 0.09;       // m from a dish's centre a utensil in it extends, at most
  int angle_steps = 180;     // over [0, pi)
  int min_in_dish_cells = 40;            // evidence cells of a utensil in a dish, at least
  double min_in_dish_half_share = 0.25;  // of them on each side of the centre
};

struct FoundUtensil {
  Eigen::Vector2d centre{0.0, 0.0};  // table frame, m
  double theta = 0.0;                // long axis from the table's x axis, [0, pi)
  double visible_length = 0.0;       // m along the axis
  UtensilVariant variant = UtensilVariant::Fork;
  double variant_confidence = 0.0;             // 0..1: how much better the chosen shape fits
  Eigen::Vector3d grasp_point{0.0, 0.0, 0.0};  // the highest point along the axis, table frame
  double median_height = 0.0;                  // of its cells above the table, m
  double middle_height = 0.0;                  // of its cells near its middle (its arch's top), m
  std::vector<int> cells;                      // height-map indices it explains
};

// Utensils among `cells` (height-map indices of cells above the table), longest line first;
// the cells no utensil explains are left in `cells`.
std::vector<FoundUtensil> findFreeUtensils(const HeightMap& map, std::vector<int>& cells,
                                           const UtensilFinderParameters& parameters = {});

// Utensils among pieces no blob explained on its own, all searched together: a utensil that
// something taller stands across (a cup over the middle of a fork) shows as two pieces.
std::vector<FoundUtensil> findBrokenUtensils(const HeightMap& map, std::vector<int>& cells,
                                             const UtensilFinderParameters& parameters = {});

// Utensils lying in a dish centred at `centre`, from `evidence` (cells standing above the
// dish's surface); the cells they explain are removed from `evidence`.
std::vector<FoundUtensil> findUtensilsThrough(const HeightMap& map, std::vector<int>& evidence,
                                              const Eigen::Vector2d& centre,
                                              const UtensilFinderParameters& parameters = {});

// Two utensils lying one on the other at almost the same angle, seen as one `u` standing a
// utensil's thickness too high over `support` (m above the table): the cells standing above
// one utensil's arch are the top one's, the rest the bottom one's; each gets its own axis
// through u's centre. Returns {bottom, top}.
std::pair<FoundUtensil, FoundUtensil> splitTwoDeep(const HeightMap& map, const FoundUtensil& u,
                                                   double support, const UtensilDimensions& dims,
                                                   bool in_dish,
                                                   const UtensilFinderParameters& parameters = {});

}  // namespace busboy
