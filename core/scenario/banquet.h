// The banquet scene: a larger table than the cell's, for planning at scale. 60 items (20 cups,
// 20 bowls, 20 utensils) on a 2.4 x 0.9 m table, generated like the paper's tiers (uniform
// positions; up to 12 sampled intersections become stable, graspable stacks of at most 3).
// Reach is not checked: the cell's UR5 reaches only the middle of such a table, so plan and time
// banquet scenes with a model that does not need the arm (SimpleTimeModel).
#pragma once

#include <cstdint>

#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "scenario/tiers.h"

namespace busboy {

TableSize banquetTable();  // 2.4 x 0.9 m
TierSpec banquetSpec();
// `base` with the banquet table.
CellParameters banquetCell(const CellParameters& base = defaultCell());
TableState generateBanquet(std::uint64_t seed, const CellParameters& base = defaultCell());

}  // namespace busboy
