// The History dock's compare view: two or more runs side by side (history/run_comparison.h).
// One table of the runs' metrics and executed actions per primitive, one column per run; the
// runs' timelines drawn on one time scale (each action where it began and as long as it took,
// coloured by its outcome, named on hover); and each run's actions as a table.
#pragma once

#include <vector>

#include <QDialog>
#include <QTableWidget>
#include <QWidget>

#include "run_comparison.h"

namespace busboy {

class CompareTimelines : public QWidget {
  Q_OBJECT

 public:
  explicit CompareTimelines(QWidget* parent = nullptr);
  void setComparison(const RunComparison& comparison);
  QSize sizeHint() const override;
  // The action drawn at `pos`, as its tooltip says it; empty between actions.
  QString describeAt(const QPoint& pos) const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  QRectF barOf(std::size_t run, const TimelineAction& action) const;
  QRectF laneOf(std::size_t run) const;

  RunComparison comparison_;
};

class HistoryCompareDialog : public QDialog {
  Q_OBJECT

 public:
  explicit HistoryCompareDialog(RunComparison comparison, QWidget* parent = nullptr);

  const RunComparison& comparison() const { return comparison_; }
  // Rows: the metrics, then the actions per primitive; a column per run.
  QTableWidget* metricsTable() const { return metrics_; }
  CompareTimelines* timelines() const { return timelines_; }
  // One per run, in the order of the runs: #, start, duration, kind, outcome, decided by.
  const std::vector<QTableWidget*>& actionTables() const { return actions_; }

 private:
  RunComparison comparison_;
  QTableWidget* metrics_;
  CompareTimelines* timelines_;
  std::vector<QTableWidget*> actions_;
};

}  // namespace busboy
