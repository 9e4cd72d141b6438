#include "history_columns.h"

#include <algorithm>
#include <tuple>

#include "common/format.h"

namespace busboy {
namespace {

// A figure not known yet sorts before every known one.
bool lessOptional(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return !a && b;
  return *a < *b;
}

}  // namespace

std::string_view title(HistoryColumn column) {
  switch (column) {
    case HistoryColumn::Id: return "Run";
    case HistoryColumn::Started: return "Started (UTC)";
    case HistoryColumn::Policy: return "Policy";
    case HistoryColumn::Tier: return "Tier";
    case HistoryColumn::Table: return "Table";
    case HistoryColumn::Cell: return "Cell";
    case HistoryColumn::Source: return "Source";
    case HistoryColumn::Status: return "Status";
    case HistoryColumn::Time: return "Time (s)";
    case HistoryColumn::OpT: return "OpT";
    case HistoryColumn::Trips: return "Trips";
    case HistoryColumn::Binned: return "Binned";
    case HistoryColumn::Failures: return "Failures";
    case HistoryColumn::Actions: return "Actions";
  }
  return "?";
}

std::string cellText(const RunSummary& run, HistoryColumn column) {
  switch (column) {
    case HistoryColumn::Id: return std::to_string(run.id);
    case HistoryColumn::Started: {
      // "2024-05-01T10:00:00.123Z" shown as "2024-05-01 10:00:00".
      std::string t = run.started_at.substr(0, 19);
      if (t.size() > 10 && t[10] == 'T') t[10] = ' ';
      return t;
    }
    case HistoryColumn::Policy: return run.policy;
    case HistoryColumn::Tier: return run.tier ? tierLabel(*run.tier) : "-";
    case HistoryColumn::Table: return run.table_label;
    case HistoryColumn::Cell: return run.simulated ? "simulated" : "robot";
    case HistoryColumn::Source: return run.source;
    case HistoryColumn::Status: return run.status;
    case HistoryColumn::Time: return run.time_s ? formatFixed(*run.time_s, 1) : "-";
    case HistoryColumn::OpT: return run.opt ? formatFixed(*run.opt, 2) : "-";
    case HistoryColumn::Trips: return std::to_string(run.trips);
    case HistoryColumn::Binned: return std::to_string(run.binned);
    case HistoryColumn::Failures: return std::to_string(run.failures);
    case HistoryColumn::Actions: return std::to_string(run.actions);
  }
  return {};
}

bool lessThan(const RunSummary& a, const RunSummary& b, HistoryColumn column) {
  switch (column) {
    case HistoryColumn::Id: return a.id < b.id;
    // ISO 8601 in UTC sorts as text; the id breaks ties in the order the runs were written.
    case HistoryColumn::Started: return std::tie(a.started_at, a.id) < std::tie(b.started_at, b.id);
    case HistoryColumn::Policy: return a.policy < b.policy;
    case HistoryColumn::Tier: return a.tier.value_or(-1) < b.tier.value_or(-1);
    case HistoryColumn::Table: return a.table_label < b.table_label;
    case HistoryColumn::Cell: return a.simulated < b.simulated;
    case HistoryColumn::Source: return a.source < b.source;
    case HistoryColumn::Status: return a.status < b.status;
    case HistoryColumn::Time: return lessOptional(a.time_s, b.time_s);
    case HistoryColumn::OpT: return lessOptional(a.opt, b.opt);
    case HistoryColumn::Trips: return a.trips < b.trips;
    case HistoryColumn::Binned: return a.binned < b.binned;
    case HistoryColumn::Failures: return a.failures < b.failures;
    case HistoryColumn::Actions: return a.actions < b.actions;
  }
  return false;
}

void sortRows(const std::vector<RunSummary>& runs, std::vector<std::size_t>& rows,
              HistoryColumn column, bool ascending) {
  if (ascending) {
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
      return lessThan(runs[a], runs[b], column);
    });
  } else {
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
      return lessThan(runs[b], runs[a], column);
    });
  }
}

}  // namespace busboy
