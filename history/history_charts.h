// What the History dock's charts draw, worked out from the filtered runs without Qt: time and
// OpT per policy and tier (mean with its spread), and time and OpT over the days (every run as
// a point with its id, and each day's mean per policy). Only runs with their figures are charted
// (a run still going, or interrupted before its end, has none).
//
// 10,000 runs: the over-the-days points are thinned for drawing (thinForDrawing) to the runs at
// the top and bottom of each slice of the time axis, per policy, so the cloud keeps its outline
// and its outliers, every drawn point is a real run that hovering names, and a redraw stays
// within its budget.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "run_summary.h"

namespace busboy {

// A sample's mean and spread; stddev is the sample standard deviation (n - 1), 0 for one value.
struct Spread {
  int count = 0;
  double mean = 0.0;
  double stddev = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Spread spreadOf(const std::vector<double>& values);

// One policy's runs on one tier group.
struct PolicySpread {
  std::string group;  // tierGroup: "Tier 2", "no tier"
  std::string policy;
  Spread time_s;  // s
  Spread opt;     // objects per trip
};

struct PerPolicyChart {
  std::vector<std::string> groups;    // in tier order, "no tier" last
  std::vector<std::string> policies;  // sorted by name
  std::vector<PolicySpread>
      cells;  // the (group, policy) pairs that have runs, by group then policy
  const PolicySpread* find(const std::string& group, const std::string& policy) const;
};

// One run on the time axis.
struct RunPoint {
  std::int64_t run = 0;
  std::int64_t started_ms = 0;  // ms since the epoch, UTC
  double time_s = 0.0;
  double opt = 0.0;
};

// One day's mean of one policy.
struct DayMean {
  int day = 0;               // days since 1970-01-01, UTC
  std::int64_t noon_ms = 0;  // where it is drawn: that day's 12:00 UTC, ms since the epoch
  int count = 0;
  double time_s = 0.0;  // mean, s
  double opt = 0.0;     // mean
};

struct PolicyDays {
  std::string policy;
  std::vector<RunPoint> runs;  // by start time
  std::vector<DayMean> days;   // by day
};

struct HistoryCharts {
  PerPolicyChart per_policy;
  std::vector<PolicyDays> over_days;  // by policy name
  int charted = 0;                    // runs with figures
  int without_figures = 0;            // filtered runs left out: no figures yet
};

// The charts of runs[shown[0]], runs[shown[1]], ...
HistoryCharts chartData(const std::vector<RunSummary>& runs, const std::vector<std::size_t>& shown);

// The time axis of the over-the-days charts: whole UTC days, ticks at midnights a whole number
// of days apart, at most `max_ticks` of them, so a tick's label names the day that starts there.
struct DayAxis {
  int first_day = 0;   // the axis starts at this day's midnight
  int end_day = 1;     // and ends at this day's midnight (after the last run's day)
  int tick_count = 2;  // ticks every (end_day - first_day) / (tick_count - 1) days
};
DayAxis dayAxis(int first_day, int last_day, int max_ticks);

enum class ChartMetric { Time, OpT };
double valueOf(const RunPoint& point, ChartMetric metric);

// Indices into `points` (sorted by start) to draw: all of them when there are at most
// 2 * `slices`, else in each of `slices` equal slices of the time span the runs with the lowest
// and the highest value of `metric` (ascending indices).
std::vector<std::size_t> thinForDrawing(const std::vector<RunPoint>& points, ChartMetric metric,
                                        int slices);

// Hovering: the point of `candidates` (indices into `points`) nearest to (x_ms, y) on screen,
// where one pixel is `ms_per_px` along and `value_per_px` up; nullopt when none is within
// `max_px`.
std::optional<std::size_t> nearestPoint(const std::vector<RunPoint>& points,
                                        const std::vector<std::size_t>& candidates,
                                        ChartMetric metric, double x_ms, double y, double ms_per_px,
                                        double value_per_px, double max_px);

}  // namespace busboy
