#include "history_browser.h"

namespace busboy {

void HistoryBrowser::setRuns(std::vector<RunSummary> runs) {
  runs_ = std::move(runs);
  choices_ = filterChoices(runs_);
  update();
}

void HistoryBrowser::setFilter(HistoryFilter filter) {
  filter_ = std::move(filter);
  update();
}

void HistoryBrowser::sortBy(HistoryColumn column, bool ascending) {
  sort_column_ = column;
  ascending_ = ascending;
  sortRows(runs_, rows_, sort_column_, ascending_);  // the shown runs and the charts stay
}

std::optional<std::size_t> HistoryBrowser::rowOf(std::int64_t id) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (runs_[rows_[r]].id == id) return r;
  }
  return std::nullopt;
}

const RunSummary* HistoryBrowser::find(std::int64_t id) const {
  for (const RunSummary& r : runs_) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

void HistoryBrowser::update() {
  rows_ = applyFilter(runs_, filter_);
  charts_ = chartData(runs_, rows_);
  sortRows(runs_, rows_, sort_column_, ascending_);
}

}  // namespace busboy
