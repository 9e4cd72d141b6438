// The History dock's charts (QtCharts), drawn from history/'s HistoryCharts: time and OpT per
// policy and tier as box plots (the box is the mean plus and minus one standard deviation, kept
// within the whiskers, which are the fastest and slowest run; the line is the mean), and time
// and OpT over the days (every run a dot, and each day's mean per policy joined by a line).
// Past 2 * kSlices runs of one policy its dots are thinned to each time slice's fastest and
// slowest run (history_charts.h thinForDrawing): the cloud keeps its outline and outliers, and
// a redraw of 10,000 runs stays far inside its 200 ms. Hovering a dot names its run, a day's
// mean its day and count, a box its figures: as a tooltip and through hovered().
//
// The dots are drawn as a QLineSeries without its line: one path for all of them, where a
// QScatterSeries makes an item per point (about five times slower at 10,000 runs).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <QTabWidget>
#include <QWidget>
#include <QtCharts/QChartView>

#include "history_charts.h"

namespace busboy {

class HistoryChartViews : public QWidget {
  Q_OBJECT

 public:
  enum class Chart { PolicyTime, PolicyOpT, DaysTime, DaysOpT };
  static constexpr int kSlices = 300;  // over the days: at most 2 dots per slice and policy

  explicit HistoryChartViews(QWidget* parent = nullptr);

  // Draws `charts`; `policies` (every loaded policy, sorted) gives each policy its colour, so a
  // policy keeps its colour whatever the filter.
  void draw(const HistoryCharts& charts, const std::vector<std::string>& policies);

  QTabWidget* tabs() const { return tabs_; }
  QtCharts::QChartView* view(Chart which) const { return views_[static_cast<std::size_t>(which)]; }
  // What hovering at `pos` (the chart view's viewport coordinates) of an over-the-days chart
  // shows; empty when nothing is within reach.
  QString describeAt(Chart which, const QPoint& pos) const;
  // Where run `run`'s dot is drawn in a chart's viewport, when it is drawn.
  std::optional<QPoint> dotPosition(Chart which, std::int64_t run) const;
  // How many dots a chart draws (after thinning), and how many box sets with runs.
  int dotsDrawn(Chart which) const;
  int boxesDrawn(Chart which) const;

 signals:
  void hovered(const QString& text);  // empty: nothing under the mouse any more

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Drawn {                      // one policy's dots as drawn in one over-the-days chart
    std::size_t policy = 0;           // index into days_
    std::vector<std::size_t> points;  // indices into days_[policy].runs
  };
  void drawPerPolicy(Chart which, const HistoryCharts& charts);
  void drawOverDays(Chart which, const HistoryCharts& charts);
  QColor colourOf(const std::string& policy) const;

  QTabWidget* tabs_;
  std::array<QtCharts::QChartView*, 4> views_{};
  std::vector<std::string> policies_;
  std::vector<PolicyDays> days_;
  std::array<std::vector<Drawn>, 2> drawn_;  // DaysTime, DaysOpT
  std::array<int, 2> boxes_{};               // PolicyTime, PolicyOpT
};

}  // namespace busboy
