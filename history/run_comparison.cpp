#include "run_comparison.h"

#include <algorithm>
#include <set>

#include "common/format.h"
#include "history_columns.h"

namespace busboy {

const ComparisonRow* RunComparison::metric(const std::string& name) const {
  for (const ComparisonRow& r : metrics) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

RunComparison compareRuns(const std::vector<RunDetails>& runs) {
  if (runs.size() < 2) {
    throw HistoryError("compare needs at least two runs, not " + std::to_string(runs.size()));
  }
  RunComparison c;
  for (const RunDetails& d : runs) c.runs.push_back(d.summary.id);
  const auto row = [&](const std::string& name, auto value) {
    ComparisonRow r{name, {}};
    for (const RunDetails& d : runs) r.values.push_back(value(d.summary));
    c.metrics.push_back(std::move(r));
  };
  const auto column = [&](HistoryColumn col) {
    row(std::string(title(col)), [col](const RunSummary& s) { return cellText(s, col); });
  };
  for (const HistoryColumn col :
       {HistoryColumn::Started, HistoryColumn::Policy, HistoryColumn::Tier, HistoryColumn::Table,
        HistoryColumn::Cell, HistoryColumn::Source, HistoryColumn::Status, HistoryColumn::Time,
        HistoryColumn::OpT, HistoryColumn::Trips, HistoryColumn::Binned}) {
    column(col);
  }
  row("Dropped", [](const RunSummary& s) { return std::to_string(s.dropped); });
  row("Left on table", [](const RunSummary& s) { return std::to_string(s.left_on_table); });
  column(HistoryColumn::Failures);
  column(HistoryColumn::Actions);
  row("Elapsed (s)", [](const RunSummary& s) { return formatFixed(s.elapsed_s, 1); });
  row("Mode", [](const RunSummary& s) { return s.mode; });
  row("Seed", [](const RunSummary& s) { return std::to_string(s.seed); });
  row("Fault", [](const RunSummary& s) { return s.fault.empty() ? std::string("-") : s.fault; });
  // The policies' parameters, every key any of the runs has.
  std::set<std::string> keys;
  for (const RunDetails& d : runs) {
    if (d.parameters.is_object()) {
      for (const auto& [key, value] : d.parameters.items()) keys.insert(key);
    }
  }
  for (const std::string& key : keys) {
    ComparisonRow r{key, {}};
    for (const RunDetails& d : runs) {
      r.values.push_back(
          d.parameters.is_object() && d.parameters.contains(key) ? d.parameters[key].dump() : "-");
    }
    c.metrics.push_back(std::move(r));
  }

  for (const Primitive p : kPrimitives) {
    CountRow r{std::string(toString(p)), {}};
    for (const RunDetails& d : runs) r.counts.push_back(d.summary.counts[p]);
    c.primitives.push_back(std::move(r));
  }
  CountRow skipped{"skipped", {}};
  for (const RunDetails& d : runs) skipped.counts.push_back(d.summary.counts.skipped);
  c.primitives.push_back(std::move(skipped));

  for (const RunDetails& d : runs) {
    c.timelines.push_back(d.timeline);
    for (const TimelineAction& a : d.timeline)
      c.longest_s = std::max(c.longest_s, a.started_s + a.measured_s);
  }
  return c;
}

}  // namespace busboy
