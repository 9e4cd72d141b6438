// Keeping item identities from one perceived table to the next. Each new detection is matched
// to an item of the expected state (the last state with the last action's planned outcome
// applied, so a pulled or stacked item is looked for where it was put) of the same kind and
// utensil variant, nearest first, within a gating distance. Matched detections take the item's
// id; the rest are new items with fresh ids; expected items no detection matched have vanished.
#pragma once

#include <string>
#include <vector>

#include "model/table_state.h"

namespace busboy {

struct TrackerParameters {
  double gate = 0.05;        // largest distance (m) between an expected item and its detection
  double moved_when = 0.01;  // a matched item that moved more than this (m) is reported moved
};

struct TrackResult {
  TableState state;                   // the detections, stacks kept, with tracked ids
  std::vector<std::string> matched;   // ids kept
  std::vector<std::string> moved;     // ids kept that moved more than moved_when
  std::vector<std::string> appeared;  // fresh ids given to unmatched detections
  std::vector<std::string> vanished;  // expected ids with no detection
};

// `detected` carries provisional ids (any unique strings); they are replaced.
TrackResult trackItems(const TableState& expected, const TableState& detected,
                       const TrackerParameters& parameters = {});

}  // namespace busboy
