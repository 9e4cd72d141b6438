// Finding single cups, bowls and utensils in a depth frame, from the table-frame height map:
// each blob standing above the table is a dish when its top lip forms a ring of a cup's or a
// bowl's radius, a utensil when it is long, narrow and low; anything else is reported as
// unexplained. (Stacks are the next step of this detector.)
#pragma once

#include <string>
#include <vector>

#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "perception/height_map.h"

namespace busboy {

struct DetectorParameters {
  double cell = 0.002;            // height-map resolution, m
  double min_height = 0.004;      // above the table: an object
  double min_area = 4e-4;         // m^2: smaller blobs are noise
  double lip_band = 0.004;        // the lip: cells within this of the blob's highest point
  double radius_tolerance = 0.012;  // m between a fitted rim and a cup's or a bowl's
  double utensil_max_height = 0.03;
  double utensil_min_aspect = 4.0;
};

struct DetectedItem {
  Item item;                // provisional id "det-N"
  double confidence = 0.0;  // 0..1: how well the blob fits the kind
};

struct Detection {
  TableState state;                      // one stack per item
  std::vector<DetectedItem> items;
  std::vector<std::string> unexplained;  // blobs of no known kind, with where and why
};

Detection detectItems(const RgbdFrame& frame, const CellParameters& cell = defaultCell(),
                      const DetectorParameters& parameters = {});

}  // namespace busboy
