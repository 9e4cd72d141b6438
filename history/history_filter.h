// The History dock's filter, applied in memory to the loaded runs (no query per change: a filter
// change on 10,000 runs redraws within 200 ms), and the values its choices offer.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "run_summary.h"

namespace busboy {

inline constexpr int kNoTier = -1;  // HistoryFilter::tier: runs on a scene file, not a tier

struct HistoryFilter {
  std::optional<std::string> policy;
  std::optional<int> tier;        // Tier as int, or kNoTier
  std::string scene;              // contained in the table label, ignoring case; empty: any
  std::optional<bool> simulated;  // true: the simulated cell (or batch simulator), false: a robot
  std::optional<std::string> status;
  std::optional<int> from_day;  // days since 1970-01-01 (UTC), both ends included
  std::optional<int> to_day;
  std::optional<std::string> source;  // live, batch

  bool matches(const RunSummary& run) const;
  bool operator==(const HistoryFilter&) const = default;
};

// Indices into `runs` of those that pass, in the order of `runs`.
std::vector<std::size_t> applyFilter(const std::vector<RunSummary>& runs,
                                     const HistoryFilter& filter);

// What the filter's choices offer: the values present in the loaded runs, sorted.
struct FilterChoices {
  std::vector<std::string> policies;
  std::vector<int> tiers;  // Tier as int, kNoTier last when some run has no tier
  std::vector<std::string> statuses;
  std::vector<std::string> sources;
  std::optional<int> first_day;  // the oldest and newest run's day
  std::optional<int> last_day;
};
FilterChoices filterChoices(const std::vector<RunSummary>& runs);

}  // namespace busboy
