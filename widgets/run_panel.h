// The Run dock: the run's figures (elapsed, time, trips, binned, OpT, failures, items left) and
// its timeline: one strip segment per action, as wide as it took, coloured by its outcome, and
// the table of predicted against measured time.
#pragma once

#include <QLabel>
#include <QTableWidget>
#include <QWidget>

#include "run_presenter.h"

namespace busboy {

class TimelineStrip : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineStrip(QWidget* parent = nullptr);
  void setRows(std::vector<TimelineRow> rows);
  QSize sizeHint() const override { return {300, 26}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<TimelineRow> rows_;
};

class RunPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RunPanel(QWidget* parent = nullptr);
  void apply(const RunPresentation& shown);
  QTableWidget* timeline() const { return table_; }
  QString figure(const QString& name) const;  // the text of one figure ("trips", "opt", ...)

 private:
  std::vector<std::pair<QString, QLabel*>> figures_;
  TimelineStrip* strip_;
  QTableWidget* table_;
};

}  // namespace busboy
