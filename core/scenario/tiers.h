// Scene generators for the paper's evaluation tiers (Section V-B):
//   0-cups, 0-bowls, 0-utensils: 6 items of one kind, no stacks;
//   1: 4 cups, 4 bowls, 4 utensils, no intersections;
//   2: 4/4/4 where up to 4 sampled intersections become stacks of at most 3 stable items;
// and, beyond the paper, "banquet": 60 items on a 2.4 x 0.9 m table (scenario/banquet.h).
// Positions are sampled uniformly over the table; an intersection makes a stack while the
// intersection budget lasts, otherwise the item is resampled. Stacks are stable (radii never
// grow upwards) and graspable within the jaw height. The same seed gives the same scene on
// every machine: only Rng::uniform01/below, arithmetic, sqrt and stableDirection() are used.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "model/cell_parameters.h"
#include "model/table_state.h"

namespace busboy {

enum class Tier { Cups0, Bowls0, Utensils0, One, Two, Banquet };

struct TierSpec {
  int cups = 0;
  int bowls = 0;
  int utensils = 0;
  int max_intersections = 0;  // sampled overlaps that may become stacks
  int max_stack_height = 1;   // items per stack at most
};

std::string_view toString(Tier tier);  // "0-cups", "0-bowls", "0-utensils", "1", "2", "banquet"
std::optional<Tier> parseTier(std::string_view name);
// The paper's tiers (not the banquet, whose table the cell's arm cannot reach).
std::span<const Tier> allTiers();
TierSpec tierSpec(Tier tier);

// The banquet tier uses banquetCell(cell), its own table.
TableState generateScene(Tier tier, std::uint64_t seed, const CellParameters& cell = defaultCell());
TableState generateScene(const TierSpec& spec, std::uint64_t seed,
                         const CellParameters& cell = defaultCell());

}  // namespace busboy
