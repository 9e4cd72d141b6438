// The History dock: every run of the run database the console writes (and busboy-eval's batch
// runs in the same file), a row of filters, the sortable runs table, the charts of the shown
// runs, and Refresh, Compare, Replay, Report, Export CSV and Delete. What is shown and how it is
// worked out is history/'s (HistoryBrowser, RunHistory); this panel shows it and forwards.
//
// The database is read on a worker thread (its own connection), so a reload after each run
// never stalls the window; filtering and sorting are in memory. Delete and compare read and
// write through a connection of the GUI thread (a few rows).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include <QFutureWatcher>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QWidget>

#include "history_browser.h"
#include "history_chart_views.h"
#include "history_compare.h"
#include "history_filter_bar.h"
#include "history_table_model.h"
#include "run_history.h"

namespace busboy {

// The panel's questions to the operator; tests answer them instead of a modal dialog.
struct HistoryDialogs {
  std::function<bool(const QString& question)> confirm;  // true: go on
  std::function<QString()> save_file;                    // the CSV file to write; empty: cancelled
  std::function<void(const QString& message)> warn;
};

class HistoryPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kMostCompared = 8;  // runs side by side in one compare view

  explicit HistoryPanel(QWidget* parent = nullptr);
  HistoryPanel(const HistoryPanel&) = delete;
  HistoryPanel& operator=(const HistoryPanel&) = delete;
  HistoryPanel(HistoryPanel&&) = delete;
  HistoryPanel& operator=(HistoryPanel&&) = delete;
  ~HistoryPanel() override;  // waits for a read in flight

  // The database to show (empty: none) and reads it.
  void setDatabase(const std::filesystem::path& path);
  const std::filesystem::path& database() const { return database_; }
  // Reads the database again on a worker thread; reloaded() follows. Asked while a read is in
  // flight, one more read follows it.
  void reload();
  bool loading() const { return loading_; }
  void setDialogs(HistoryDialogs dialogs);

  // The runs of the selected rows, in the table's order; selecting by ids.
  std::vector<std::int64_t> selectedRuns() const;
  void selectRuns(const std::vector<std::int64_t>& ids);

  // What the buttons do, after their dialogs. Compare: the view, or nullptr (with the reason
  // on the status line) unless 2 to kMostCompared runs are selected.
  HistoryCompareDialog* compareSelected();
  bool exportCsv(const QString& path);
  // Deletes the selected runs once the operator confirms; false when cancelled or refused.
  bool deleteSelected();

  const HistoryBrowser& browser() const { return browser_; }
  HistoryFilterBar* filterBar() const { return filters_; }
  QTableView* table() const { return table_; }
  HistoryTableModel* model() const { return model_; }
  HistoryChartViews* charts() const { return charts_; }
  QLabel* statusLine() const { return status_; }
  QPushButton* button(const QString& object_name) const;

 signals:
  void replayRequested(qint64 run_id);
  void reportRequested();  // the window asks where and writes it (widgets/history_report.h)
  void reloaded();

 private:
  struct Loaded {
    std::vector<RunSummary> runs;
    std::string error;
    bool missing = false;  // no file yet: the engine makes it (a reader never does)
  };
  void showLoaded(Loaded loaded);
  void applyFilter();
  void redrawCharts();
  void updateButtons();
  void showCounts();
  RunHistory* history();

  std::filesystem::path database_;
  HistoryBrowser browser_;
  HistoryFilterBar* filters_;
  HistoryTableModel* model_;
  QTableView* table_;
  HistoryChartViews* charts_;
  QLabel* status_;
  std::vector<QPushButton*> buttons_;
  HistoryDialogs dialogs_;
  std::unique_ptr<RunHistory> history_;  // the GUI thread's connection, opened when needed
  QFutureWatcher<Loaded> watcher_;
  bool loading_ = false;
  bool reload_pending_ = false;
  QString load_error_;
};

}  // namespace busboy
