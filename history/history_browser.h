// What the History dock shows, without widgets: the loaded runs, the filter, the table's sort
// order, the shown rows and the charts of the shown runs. The panel (widgets/history_panel.h)
// hands it what the operator chose and draws what it holds; everything here is in memory, so a
// filter change on 10,000 runs costs a few milliseconds before the drawing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "history_charts.h"
#include "history_columns.h"
#include "history_filter.h"
#include "run_summary.h"

namespace busboy {

class HistoryBrowser {
 public:
  HistoryBrowser() = default;
  HistoryBrowser(const HistoryBrowser&) = default;
  HistoryBrowser& operator=(const HistoryBrowser&) = default;
  HistoryBrowser(HistoryBrowser&&) = default;
  HistoryBrowser& operator=(HistoryBrowser&&) = default;
  ~HistoryBrowser() = default;

  // New runs (a reload); the filter and the sort stay.
  void setRuns(std::vector<RunSummary> runs);
  void setFilter(HistoryFilter filter);
  void sortBy(HistoryColumn column, bool ascending);

  const std::vector<RunSummary>& runs() const { return runs_; }
  const HistoryFilter& filter() const { return filter_; }
  HistoryColumn sortColumn() const { return sort_column_; }
  bool sortAscending() const { return ascending_; }
  // The shown runs (those passing the filter) in the table's order, as indices into runs().
  const std::vector<std::size_t>& rows() const { return rows_; }
  std::size_t rowCount() const { return rows_.size(); }
  const RunSummary& row(std::size_t r) const { return runs_.at(rows_.at(r)); }
  // The table row of run `id`, when it is shown.
  std::optional<std::size_t> rowOf(std::int64_t id) const;
  const RunSummary* find(std::int64_t id) const;
  const FilterChoices& choices() const { return choices_; }
  const HistoryCharts& charts() const { return charts_; }

 private:
  void update();

  std::vector<RunSummary> runs_;
  HistoryFilter filter_;
  HistoryColumn sort_column_ = HistoryColumn::Id;
  bool ascending_ = false;  // newest first
  std::vector<std::size_t> rows_;
  FilterChoices choices_;
  HistoryCharts charts_;
};

}  // namespace busboy
