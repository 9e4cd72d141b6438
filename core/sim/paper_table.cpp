#include "sim/paper_table.h"

#include <array>

namespace busboy {
namespace {

constexpr std::array<PaperRow, 15> kTableOne{{
    {"0-cups", "random", 78.2, 0.8, 0},
    {"0-cups", "stack", 58.5, 2.0, 0},
    {"0-cups", "pull", 48.8, 1.6, 2},
    {"0-bowls", "random", 63.3, 1.0, 0},
    {"0-bowls", "stack", 60.2, 2.0, 0},
    {"0-bowls", "pull", 41.3, 1.8, 0},
    {"0-utensils", "random", 64.1, 1.0, 0},
    {"0-utensils", "stack", 64.3, 1.8, 0},
    {"0-utensils", "pull", 55.3, 1.8, 1},
    {"1", "random", 121.3, 1.0, 1},
    {"1", "stack", 111.3, 2.0, 2},
    {"1", "pull", 102.1, 1.6, 3},
    {"2", "random", 93.5, 1.4, 0},
    {"2", "stack", 88.2, 2.6, 2},
    {"2", "pull", 84.2, 2.3, 3},
}};

}  // namespace

std::span<const PaperRow> paperTableOne() { return kTableOne; }

std::optional<PaperRow> paperRow(std::string_view tier, std::string_view policy) {
  for (const PaperRow& row : kTableOne) {
    if (row.tier == tier && row.policy == policy) return row;
  }
  return std::nullopt;
}

}  // namespace busboy
