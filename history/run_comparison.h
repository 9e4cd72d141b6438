// Two or more runs side by side, as the compare view shows them: one column per run, rows of
// metrics (policy, table, figures, the policy's parameters), rows of executed actions per
// primitive, and each run's timeline.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "run_history.h"

namespace busboy {

struct ComparisonRow {
  std::string name;
  std::vector<std::string> values;  // one per run, "-" where a run has none
};

struct CountRow {
  std::string name;         // the primitive ("grasp", ...), or "skipped"
  std::vector<int> counts;  // one per run
};

struct RunComparison {
  std::vector<std::int64_t> runs;  // in the order asked for
  std::vector<ComparisonRow> metrics;
  std::vector<CountRow> primitives;                    // every primitive, then skips
  std::vector<std::vector<TimelineAction>> timelines;  // one per run
  double longest_s = 0.0;  // the end of the longest timeline: one scale for every run, s
  // The metric row called `name` (nullptr if there is none).
  const ComparisonRow* metric(const std::string& name) const;
};

// Throws HistoryError when fewer than two runs are given.
RunComparison compareRuns(const std::vector<RunDetails>& runs);

}  // namespace busboy
