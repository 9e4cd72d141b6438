#include "history_chart_views.h"

#include <algorithm>
#include <cmath>

#include <QDateTime>
#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QToolTip>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QBoxSet>
#include <QtCharts/QDateTimeAxis>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include "common/format.h"

namespace busboy {
namespace {

using namespace QtCharts;

constexpr double kReachPx = 8.0;  // how near the mouse a point must be to be named

// Colours told apart by most eyes (Okabe and Ito), one per policy in name order.
const QColor kPolicyColours[] = {QColor(0, 114, 178),   QColor(230, 159, 0),  QColor(0, 158, 115),
                                 QColor(204, 121, 167), QColor(86, 180, 233), QColor(213, 94, 0),
                                 QColor(120, 120, 120), QColor(240, 228, 66)};

bool isTime(HistoryChartViews::Chart c) {
  return c == HistoryChartViews::Chart::PolicyTime || c == HistoryChartViews::Chart::DaysTime;
}
ChartMetric metricOf(HistoryChartViews::Chart c) {
  return isTime(c) ? ChartMetric::Time : ChartMetric::OpT;
}
std::size_t daysIndex(HistoryChartViews::Chart c) {
  return c == HistoryChartViews::Chart::DaysTime ? 0 : 1;
}
QString figure(ChartMetric m, double v) {
  return QString::fromStdString(m == ChartMetric::Time ? formatSeconds(v) : formatFixed(v, 2));
}

QString when(std::int64_t ms) {
  return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString("yyyy-MM-dd hh:mm");
}

void clearChart(QChart* chart) {
  chart->removeAllSeries();
  for (QAbstractAxis* a : chart->axes()) {
    chart->removeAxis(a);
    delete a;
  }
}

// The charts share a dock with a table: small type, the units in the title, no axis titles.
QFont smaller(QFont font, double factor) {
  font.setPointSizeF(font.pointSizeF() * factor);
  return font;
}

void styleAxis(QAbstractAxis* axis, const QFont& font) {
  axis->setLabelsFont(font);
  axis->setTitleVisible(false);
}

// The chart's x axis as given and its value axis, styled alike and attached; the value axis.
QValueAxis* attachAxes(QChart* chart, QAbstractAxis* x, HistoryChartViews::Chart which,
                       const QFont& font) {
  auto* y = new QValueAxis;
  y->setLabelFormat(isTime(which) ? "%.0f" : "%.1f");
  const QFont labels = smaller(font, 0.85);
  styleAxis(x, labels);
  styleAxis(y, labels);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  return y;
}

QChartView* chartView(const QString& title, QWidget* parent) {
  auto* chart = new QChart;
  chart->setTitle(title);
  QFont title_font = smaller(parent->font(), 0.95);
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->setAnimationOptions(QChart::NoAnimation);  // a redraw is at once, and within its budget
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setFont(smaller(parent->font(), 0.85));
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMouseTracking(true);
  view->viewport()->setMouseTracking(true);
  view->setMinimumSize(160, 140);
  return view;
}

}  // namespace

HistoryChartViews::HistoryChartViews(QWidget* parent)
    : QWidget(parent), tabs_(new QTabWidget(this)) {
  const QString titles[] = {tr("Time to clear per policy (s)"), tr("Objects per trip per policy"),
                            tr("Time to clear over the days (s)"),
                            tr("Objects per trip over the days")};
  for (std::size_t i = 0; i < views_.size(); ++i) {
    views_[i] = chartView(titles[i], this);
    views_[i]->viewport()->installEventFilter(this);
  }
  const auto page = [this](QChartView* a, QChartView* b) {
    auto* w = new QWidget(tabs_);
    auto* row = new QHBoxLayout(w);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(a);
    row->addWidget(b);
    return w;
  };
  tabs_->addTab(page(views_[0], views_[1]), tr("Per policy"));
  tabs_->addTab(page(views_[2], views_[3]), tr("Over the days"));
  tabs_->setTabToolTip(
      0,
      tr("Per tier: the box is the mean \u00b1 one standard deviation, the whiskers the fastest and "
         "slowest run (lowest and highest OpT), the line the mean"));
  tabs_->setTabToolTip(
      1, tr("Every run a dot (past %1 runs of a policy, each slice of time keeps its extremes), "
            "each day's mean a line; hover a dot to see its run")
             .arg(2 * kSlices));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
}

QColor HistoryChartViews::colourOf(const std::string& policy) const {
  const auto it = std::find(policies_.begin(), policies_.end(), policy);
  const auto i = static_cast<std::size_t>(it - policies_.begin());
  return kPolicyColours[i % std::size(kPolicyColours)];
}

void HistoryChartViews::draw(const HistoryCharts& charts,
                             const std::vector<std::string>& policies) {
  policies_ = policies;
  days_ = charts.over_days;
  drawPerPolicy(Chart::PolicyTime, charts);
  drawPerPolicy(Chart::PolicyOpT, charts);
  drawOverDays(Chart::DaysTime, charts);
  drawOverDays(Chart::DaysOpT, charts);
}

void HistoryChartViews::drawPerPolicy(Chart which, const HistoryCharts& charts) {
  QChart* chart = view(which)->chart();
  clearChart(chart);
  const ChartMetric metric = metricOf(which);
  auto* x = new QBarCategoryAxis;
  for (const std::string& g : charts.per_policy.groups) x->append(QString::fromStdString(g));
  QValueAxis* y = attachAxes(chart, x, which, font());
  double top = 0.0;
  int boxes = 0;
  for (const std::string& policy : charts.per_policy.policies) {
    auto* series = new QBoxPlotSeries;
    series->setName(QString::fromStdString(policy));
    series->setBrush(colourOf(policy));
    std::vector<std::optional<Spread>> spreads;
    for (const std::string& group : charts.per_policy.groups) {
      auto* set = new QBoxSet(QString::fromStdString(group));
      const PolicySpread* cell = charts.per_policy.find(group, policy);
      if (cell) {
        const Spread& s = metric == ChartMetric::Time ? cell->time_s : cell->opt;
        set->setValue(QBoxSet::LowerExtreme, s.min);
        set->setValue(QBoxSet::LowerQuartile, std::max(s.min, s.mean - s.stddev));
        set->setValue(QBoxSet::Median, s.mean);
        set->setValue(QBoxSet::UpperQuartile, std::min(s.max, s.mean + s.stddev));
        set->setValue(QBoxSet::UpperExtreme, s.max);
        top = std::max(top, s.max);
        spreads.emplace_back(s);
        ++boxes;
      } else {
        // Every category needs a box in each series; this policy has no runs here: draw none.
        set->setPen(Qt::NoPen);
        set->setBrush(Qt::NoBrush);
        spreads.emplace_back(std::nullopt);
      }
      series->append(set);
    }
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
    connect(series, &QBoxPlotSeries::hovered, this,
            [this, series, spreads, metric, policy](bool on, QBoxSet* set) {
              const int i = series->boxSets().indexOf(set);
              if (!on || i < 0 || !spreads[static_cast<std::size_t>(i)]) {
                emit hovered({});
                return;
              }
              const Spread& s = *spreads[static_cast<std::size_t>(i)];
              const QString text =
                  tr("%1 on %2: mean %3, sd %4, min %5, max %6, %7 runs")
                      .arg(QString::fromStdString(policy), set->label(), figure(metric, s.mean),
                           figure(metric, s.stddev), figure(metric, s.min), figure(metric, s.max))
                      .arg(s.count);
              QToolTip::showText(QCursor::pos(), text);
              emit hovered(text);
            });
  }
  y->setRange(0.0, top > 0.0 ? top * 1.1 : 1.0);
  y->applyNiceNumbers();
  boxes_[isTime(which) ? 0 : 1] = boxes;
}

void HistoryChartViews::drawOverDays(Chart which, const HistoryCharts& charts) {
  QChart* chart = view(which)->chart();
  clearChart(chart);
  const ChartMetric metric = metricOf(which);
  auto* x = new QDateTimeAxis;
  x->setFormat("MM-dd");
  QValueAxis* y = attachAxes(chart, x, which, font());
  std::vector<Drawn>& drawn = drawn_[daysIndex(which)];
  drawn.clear();
  std::int64_t first = 0;
  std::int64_t last = 0;
  double top = 0.0;
  bool any = false;
  for (std::size_t p = 0; p < charts.over_days.size(); ++p) {
    const PolicyDays& d = charts.over_days[p];
    const QColor colour = colourOf(d.policy);
    Drawn shown{p, thinForDrawing(d.runs, metric, kSlices)};
    QVector<QPointF> dots;
    dots.reserve(static_cast<int>(shown.points.size()));
    for (const std::size_t i : shown.points) {
      const RunPoint& r = d.runs[i];
      dots.append(QPointF(static_cast<double>(r.started_ms), valueOf(r, metric)));
    }
    for (const RunPoint& r : d.runs) {
      first = any ? std::min(first, r.started_ms) : r.started_ms;
      last = any ? std::max(last, r.started_ms) : r.started_ms;
      top = std::max(top, valueOf(r, metric));
      any = true;
    }
    auto* dot_series = new QLineSeries;
    QColor faint = colour;
    faint.setAlpha(150);
    QPen dot_pen(faint, 3.0);
    dot_pen.setStyle(Qt::NoPen);  // the points only
    dot_series->setPen(dot_pen);
    dot_series->setPointsVisible(true);
    dot_series->replace(dots);
    auto* means = new QLineSeries;
    means->setName(QString::fromStdString(d.policy));
    means->setPen(QPen(colour.darker(130), 2.0));
    means->setPointsVisible(true);
    QVector<QPointF> line;
    for (const DayMean& m : d.days) {
      line.append(
          QPointF(static_cast<double>(m.noon_ms), metric == ChartMetric::Time ? m.time_s : m.opt));
    }
    means->replace(line);
    for (QLineSeries* s : {dot_series, means}) {
      chart->addSeries(s);
      s->attachAxis(x);
      s->attachAxis(y);
    }
    for (QLegendMarker* marker : chart->legend()->markers(dot_series)) marker->setVisible(false);
    drawn.push_back(std::move(shown));
  }
  if (!any) first = last = QDateTime::currentMSecsSinceEpoch();
  constexpr std::int64_t kDay = 86'400'000;
  const DayAxis days = dayAxis(utcDay(first), utcDay(last), 7);
  x->setRange(QDateTime::fromMSecsSinceEpoch(days.first_day * kDay, Qt::UTC),
              QDateTime::fromMSecsSinceEpoch(days.end_day * kDay, Qt::UTC));
  x->setTickCount(days.tick_count);
  y->setRange(0.0, top > 0.0 ? top * 1.1 : 1.0);
  y->applyNiceNumbers();
}

int HistoryChartViews::dotsDrawn(Chart which) const {
  if (which == Chart::PolicyTime || which == Chart::PolicyOpT) return 0;
  int n = 0;
  for (const Drawn& d : drawn_[daysIndex(which)]) n += static_cast<int>(d.points.size());
  return n;
}

int HistoryChartViews::boxesDrawn(Chart which) const {
  if (which == Chart::DaysTime || which == Chart::DaysOpT) return 0;
  return boxes_[isTime(which) ? 0 : 1];
}

QString HistoryChartViews::describeAt(Chart which, const QPoint& pos) const {
  if (which == Chart::PolicyTime || which == Chart::PolicyOpT) return {};
  QChart* chart = view(which)->chart();
  if (chart->series().isEmpty()) return {};
  const QPointF at = chart->mapFromScene(view(which)->mapToScene(pos));
  const QRectF area = chart->plotArea();
  if (!area.adjusted(-kReachPx, -kReachPx, kReachPx, kReachPx).contains(at) || area.width() <= 0 ||
      area.height() <= 0)
    return {};
  const QPointF value = chart->mapToValue(at, chart->series().first());
  const auto* x = qobject_cast<const QDateTimeAxis*>(chart->axes(Qt::Horizontal).value(0));
  const auto* y = qobject_cast<const QValueAxis*>(chart->axes(Qt::Vertical).value(0));
  if (!x || !y) return {};
  const double ms_per_px =
      static_cast<double>(x->max().toMSecsSinceEpoch() - x->min().toMSecsSinceEpoch()) /
      area.width();
  const double value_per_px = (y->max() - y->min()) / area.height();
  const ChartMetric metric = metricOf(which);
  const auto distance = [&](double x_ms, double v) {
    return std::hypot((x_ms - value.x()) / ms_per_px, (v - value.y()) / value_per_px);
  };
  const RunPoint* best = nullptr;
  const PolicyDays* best_policy = nullptr;
  double best_px = kReachPx;
  for (const Drawn& d : drawn_[daysIndex(which)]) {
    const PolicyDays& days = days_[d.policy];
    const auto i = nearestPoint(days.runs, d.points, metric, value.x(), value.y(), ms_per_px,
                                value_per_px, best_px);
    if (!i) continue;
    best = &days.runs[*i];
    best_policy = &days;
    best_px = distance(static_cast<double>(best->started_ms), valueOf(*best, metric));
  }
  if (best) {
    return tr("run %1: %2, started %3, time %4, OpT %5")
        .arg(best->run)
        .arg(QString::fromStdString(best_policy->policy), when(best->started_ms),
             figure(ChartMetric::Time, best->time_s), figure(ChartMetric::OpT, best->opt));
  }
  for (const PolicyDays& days : days_) {
    for (const DayMean& m : days.days) {
      const double v = metric == ChartMetric::Time ? m.time_s : m.opt;
      if (distance(static_cast<double>(m.noon_ms), v) <= kReachPx) {
        return tr("%1 on %2: mean %3 over %4 runs")
            .arg(QString::fromStdString(days.policy), QString::fromStdString(isoDay(m.day)),
                 figure(metric, v))
            .arg(m.count);
      }
    }
  }
  return {};
}

std::optional<QPoint> HistoryChartViews::dotPosition(Chart which, std::int64_t run) const {
  if (which == Chart::PolicyTime || which == Chart::PolicyOpT) return std::nullopt;
  QChart* chart = view(which)->chart();
  if (chart->series().isEmpty()) return std::nullopt;
  for (const Drawn& d : drawn_[daysIndex(which)]) {
    for (const std::size_t i : d.points) {
      const RunPoint& r = days_[d.policy].runs[i];
      if (r.run != run) continue;
      const QPointF in_chart = chart->mapToPosition(
          QPointF(static_cast<double>(r.started_ms), valueOf(r, metricOf(which))),
          chart->series().first());
      return view(which)->mapFromScene(chart->mapToScene(in_chart));
    }
  }
  return std::nullopt;
}

bool HistoryChartViews::eventFilter(QObject* watched, QEvent* event) {
  for (const Chart which : {Chart::DaysTime, Chart::DaysOpT}) {
    if (watched != view(which)->viewport()) continue;
    if (event->type() == QEvent::MouseMove) {
      const auto* move = static_cast<QMouseEvent*>(event);
      const QString text = describeAt(which, move->pos());
      if (text.isEmpty()) {
        QToolTip::hideText();
      } else {
        QToolTip::showText(move->globalPos(), text, view(which)->viewport());
      }
      emit hovered(text);
    } else if (event->type() == QEvent::Leave) {
      emit hovered({});
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace busboy
