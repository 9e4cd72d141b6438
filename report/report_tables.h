// The figures of a report, worked out without Qt: the paper's Table I over a selection of runs
// (per tier and policy: time and OpT with their spread, failures, and the time and OpT ratios
// against Random on the same tier), and the rows naming every run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "history_charts.h"
#include "history_filter.h"
#include "run_summary.h"

namespace busboy {

struct TableOneRow {
  std::string group;  // tierGroup: "Tier 2", "no tier"
  std::string policy;
  int runs = 0;   // with figures
  Spread time_s;  // s
  Spread opt;
  double failures = 0.0;  // mean per run
  int failures_total = 0;
  // Random's mean over this policy's on the same tier (Table I's Time Ratio: how many times
  // faster), and this policy's OpT over Random's; nullopt when the tier has no Random runs.
  std::optional<double> time_ratio;
  std::optional<double> opt_ratio;
};

// By tier (as the charts order them), then policy: random, pull, stack, consolidate, others
// by name. Runs without figures (still going, interrupted) are left out.
std::vector<TableOneRow> tableOne(const std::vector<RunSummary>& runs,
                                  const std::vector<std::size_t>& shown);

// The filter in words, as the report names its selection: "policy consolidate, Tier 2, batch
// runs, 2026-12-01 to 2026-12-16"; "every run" when nothing is filtered.
std::string describeFilter(const HistoryFilter& filter);

// "54.7 ± 3.2" (one decimal for seconds), "4.00 ± 0.10" (two for OpT).
std::string meanWithSpread(const Spread& s, int decimals);

}  // namespace busboy
