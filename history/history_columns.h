// The History dock's table columns: each one's title, the text of a run's cell, and its order
// for sorting (by value, not by text: 9.5 s sorts before 10 s).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "run_summary.h"

namespace busboy {

enum class HistoryColumn {
  Id,
  Started,
  Policy,
  Tier,
  Table,
  Cell,
  Source,
  Status,
  Time,
  OpT,
  Trips,
  Binned,
  Failures,
  Actions
};
inline constexpr std::size_t kHistoryColumnCount = 14;
std::string_view title(HistoryColumn column);  // "Time (s)", ...
std::string cellText(const RunSummary& run, HistoryColumn column);
// Strict order of a and b by `column`; ties are left to the caller (a stable sort keeps them).
bool lessThan(const RunSummary& a, const RunSummary& b, HistoryColumn column);

// Sorts `rows` (indices into `runs`) by `column`, stable, ascending or descending.
void sortRows(const std::vector<RunSummary>& runs, std::vector<std::size_t>& rows,
              HistoryColumn column, bool ascending);

}  // namespace busboy
