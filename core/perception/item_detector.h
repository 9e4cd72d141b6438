// From an RGB-D frame to the table state: cups, bowls, utensils and stacks of them, in the table
// frame, from the table-frame height map (perception/height_map.h) of the depth, completed where
// the colour shows metal that the depth lost (perception/metal_pixels.h).
//
//  1. Dish rims: circle Hough on the height map's lip cells with each kind's known rim radius;
//     concentric rims make one stack whose composition follows from the rims' heights
//     (perception/dish_finder.h).
//  2. Every cell a dish stack's own surface explains is its; a cell standing above that surface
//     (or just outside its rims) is evidence of a utensil lying in it.
//  3. Free utensils: lines peeled off the remaining cells; utensils crossing at one centre are a
//     stack, the higher on top (perception/utensil_finder.h).
//  4. Utensils in each dish: lines through its centre over its evidence.
//  5. What is left, if large enough, is reported as unexplained with where it is and its size.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "perception/dish_finder.h"
#include "perception/metal_pixels.h"
#include "perception/rgbd_frame.h"
#include "perception/utensil_finder.h"

namespace busboy {

struct DetectorParameters {
  double cell = 0.002;        // height-map resolution, m
  double min_height = 0.004;  // m above the table: an object (4.5 sigma of the D455's depth noise)
  double min_area = 4e-4;     // m^2: a smaller unexplained blob is noise
  double utensil_rise = 0.004;      // m above a dish's surface: a utensil lying in it
  double metal_rise = 0.001;        // m above it where the colour shows metal (a flat utensil)
  double utensil_max_rise = 0.03;   // m above a dish's surface: higher is not a utensil in it
  double dish_margin = 0.003;       // m beyond a stack's outer rim that still belongs to it
  double utensil_stack_gap = 0.02;  // m between the centres of utensils stacked crosswise
  DishFinderParameters dishes{};
  UtensilFinderParameters utensils{};
  MetalColourParameters metal{};
};

struct DetectedItem {
  Item item;                        // provisional id "det-N"
  double confidence = 0.0;          // 0..1: how well what was seen fits the kind
  double variant_confidence = 0.0;  // utensils: 0..1, how clearly fork or spoon
  double radius = 0.0;              // dishes: the fitted rim radius, m
  double visible_length = 0.0;      // utensils: m seen along the axis
  std::optional<Eigen::Vector3d>
      grasp_point;  // utensils: the highest point on the axis, table frame
};

// A blob of no known kind: where it is, so a console can mark it, and why it is unexplained.
struct UnexplainedBlob {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // table frame, m
  double top = 0.0;                                  // highest point above the table, m
  double area = 0.0;                                 // m^2
  std::string description;  // "blob at (x, y), 12 mm high, 9 cm^2: no known kind"
};

struct Detection {
  TableState state;                 // the stacks, bottom to top, with the items' provisional ids
  std::vector<DetectedItem> items;  // every item, stack by stack, bottom to top
  std::vector<UnexplainedBlob> unexplained;  // blobs of no known kind
};

// Renames the detection's items as scene files name them: "cup-1", "bowl-2", "fork-1", ...
// numbered per kind in the detection's order.
void nameByKind(Detection& detection);

// Throws FrameError for a frame that cannot be a view of the table: image sizes that do not
// match the intrinsics, no depth at all, or depth that sees nothing of the table.
Detection detectItems(const RgbdFrame& frame, const CellParameters& cell = defaultCell(),
                      const DetectorParameters& parameters = {});

}  // namespace busboy
