#include "history_charts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace busboy {

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sum = 0.0;
  s.min = values.front();
  s.max = values.front();
  for (const double v : values) {
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) squares += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return s;
}

const PolicySpread* PerPolicyChart::find(const std::string& group,
                                         const std::string& policy) const {
  for (const PolicySpread& c : cells) {
    if (c.group == group && c.policy == policy) return &c;
  }
  return nullptr;
}

DayAxis dayAxis(int first_day, int last_day, int max_ticks) {
  const int days = std::max(1, last_day - first_day + 1);
  const int intervals = std::max(1, max_ticks - 1);
  const int step = (days + intervals - 1) / intervals;  // days between ticks
  const int ticks = (days + step - 1) / step;           // intervals that cover every day
  return DayAxis{first_day, first_day + ticks * step, ticks + 1};
}

double valueOf(const RunPoint& point, ChartMetric metric) {
  return metric == ChartMetric::Time ? point.time_s : point.opt;
}

HistoryCharts chartData(const std::vector<RunSummary>& runs,
                        const std::vector<std::size_t>& shown) {
  HistoryCharts charts;
  // Group key: the tier's index, "no tier" after every tier.
  constexpr int kUntiered = std::numeric_limits<int>::max();
  struct Values {
    std::vector<double> time_s, opt;
  };
  std::map<std::pair<int, std::string>, Values> per_policy;
  std::map<std::string, PolicyDays> over_days;
  for (const std::size_t i : shown) {
    const RunSummary& r = runs[i];
    if (!r.time_s || !r.opt) {
      ++charts.without_figures;
      continue;
    }
    ++charts.charted;
    Values& v = per_policy[{r.tier.value_or(kUntiered), r.policy}];
    v.time_s.push_back(*r.time_s);
    v.opt.push_back(*r.opt);
    if (r.started_ms) {
      PolicyDays& d = over_days[r.policy];
      d.policy = r.policy;
      d.runs.push_back(RunPoint{r.id, *r.started_ms, *r.time_s, *r.opt});
    }
  }

  std::vector<std::string> policies;
  for (const auto& [key, values] : per_policy) {
    const std::string group =
        tierGroup(key.first == kUntiered ? std::nullopt : std::optional<int>(key.first));
    if (charts.per_policy.groups.empty() || charts.per_policy.groups.back() != group)
      charts.per_policy.groups.push_back(group);
    policies.push_back(key.second);
    charts.per_policy.cells.push_back(
        PolicySpread{group, key.second, spreadOf(values.time_s), spreadOf(values.opt)});
  }
  std::sort(policies.begin(), policies.end());
  policies.erase(std::unique(policies.begin(), policies.end()), policies.end());
  charts.per_policy.policies = std::move(policies);

  for (auto& [policy, days] : over_days) {
    std::stable_sort(days.runs.begin(), days.runs.end(), [](const RunPoint& a, const RunPoint& b) {
      return a.started_ms < b.started_ms;
    });
    // Runs are by start, so each day's runs are consecutive.
    for (std::size_t b = 0; b < days.runs.size();) {
      const int day = utcDay(days.runs[b].started_ms);
      DayMean m;
      m.day = day;
      m.noon_ms = static_cast<std::int64_t>(day) * 86'400'000 + 43'200'000;
      std::size_t e = b;
      while (e < days.runs.size() && utcDay(days.runs[e].started_ms) == day) {
        m.time_s += days.runs[e].time_s;
        m.opt += days.runs[e].opt;
        ++e;
      }
      m.count = static_cast<int>(e - b);
      m.time_s /= m.count;
      m.opt /= m.count;
      days.days.push_back(m);
      b = e;
    }
    charts.over_days.push_back(std::move(days));
  }
  return charts;
}

std::vector<std::size_t> thinForDrawing(const std::vector<RunPoint>& points, ChartMetric metric,
                                        int slices) {
  std::vector<std::size_t> keep;
  if (slices < 1 || points.size() <= 2 * static_cast<std::size_t>(slices)) {
    keep.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) keep[i] = i;
    return keep;
  }
  const std::int64_t first = points.front().started_ms;
  const double span = static_cast<double>(points.back().started_ms - first) + 1.0;
  for (std::size_t b = 0; b < points.size();) {
    const auto slice =
        static_cast<int>(static_cast<double>(points[b].started_ms - first) / span * slices);
    std::size_t low = b;
    std::size_t high = b;
    std::size_t e = b;
    while (e < points.size() && static_cast<int>(static_cast<double>(points[e].started_ms - first) /
                                                 span * slices) == slice) {
      if (valueOf(points[e], metric) < valueOf(points[low], metric)) low = e;
      if (valueOf(points[e], metric) > valueOf(points[high], metric)) high = e;
      ++e;
    }
    keep.push_back(std::min(low, high));
    if (low != high) keep.push_back(std::max(low, high));
    b = e;
  }
  return keep;
}

std::optional<std::size_t> nearestPoint(const std::vector<RunPoint>& points,
                                        const std::vector<std::size_t>& candidates,
                                        ChartMetric metric, double x_ms, double y, double ms_per_px,
                                        double value_per_px, double max_px) {
  if (ms_per_px <= 0.0 || value_per_px <= 0.0) return std::nullopt;
  std::optional<std::size_t> best;
  double best_d2 = max_px * max_px;
  for (const std::size_t i : candidates) {
    const double dx = (static_cast<double>(points[i].started_ms) - x_ms) / ms_per_px;
    const double dy = (valueOf(points[i], metric) - y) / value_per_px;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace busboy
