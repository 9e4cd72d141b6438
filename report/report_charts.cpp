#include "report_charts.h"

#include <algorithm>
#include <cmath>

#include <QDateTime>
#include <QPainter>

#include "outcome_colours.h"

namespace busboy {
namespace {

constexpr int kLeft = 70, kRight = 20, kTop = 34, kBottom = 60;

QColor policyColour(const std::string& policy, std::size_t index) {
  if (policy == "random") return QColor(120, 120, 120);
  if (policy == "pull") return QColor(199, 21, 133);  // the paper's VioletRed
  if (policy == "stack") return QColor(30, 90, 200);  // the paper's blue
  if (policy == "consolidate") return QColor(0, 150, 90);
  static const QColor kOthers[] = {QColor(230, 140, 0), QColor(120, 60, 170), QColor(0, 150, 170)};
  return kOthers[index % 3];
}

const char* metricName(ChartMetric m) {
  return m == ChartMetric::Time ? "time to clear (s)" : "objects per trip";
}

// A round step for about `ticks` ticks over [0, top].
double niceStep(double top, int ticks) {
  const double raw = std::max(top, 1e-9) / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (raw <= m * magnitude) return m * magnitude;
  }
  return 10.0 * magnitude;
}

struct Frame {
  QRectF plot;
  double y_max = 1.0;
  double y(double v) const { return plot.bottom() - v / y_max * plot.height(); }
};

// Axes, horizontal grid and the title; the y axis from 0 to a round value above `top`.
Frame drawAxes(QPainter& p, const QImage& image, double top, const QString& title) {
  Frame f;
  f.plot = QRectF(kLeft, kTop, image.width() - kLeft - kRight, image.height() - kTop - kBottom);
  const double step = niceStep(top * 1.1, 5);
  f.y_max = std::max(step, std::ceil(top * 1.1 / step) * step);
  p.setPen(Qt::black);
  p.drawText(QRectF(0, 4, image.width(), 24), Qt::AlignHCenter | Qt::AlignVCenter, title);
  for (double v = 0.0; v <= f.y_max + 1e-9; v += step) {
    p.setPen(QColor(225, 225, 225));
    p.drawLine(QPointF(f.plot.left(), f.y(v)), QPointF(f.plot.right(), f.y(v)));
    p.setPen(Qt::black);
    p.drawText(QRectF(0, f.y(v) - 9, kLeft - 6, 18), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v, 'g', 4));
  }
  p.drawLine(f.plot.bottomLeft(), f.plot.bottomRight());
  p.drawLine(f.plot.bottomLeft(), f.plot.topLeft());
  return f;
}

void drawLegend(QPainter& p, const QImage& image, const std::vector<std::string>& policies) {
  double x = kLeft;
  const double y = image.height() - 20;
  for (std::size_t i = 0; i < policies.size(); ++i) {
    p.fillRect(QRectF(x, y - 6, 12, 12), policyColour(policies[i], i));
    p.setPen(Qt::black);
    const QString name = QString::fromStdString(policies[i]);
    p.drawText(QPointF(x + 16, y + 5), name);
    x += 30 + p.fontMetrics().horizontalAdvance(name);
  }
}

QImage blank(int width, int height) {
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  return image;
}

}  // namespace

QImage drawPerPolicy(const PerPolicyChart& chart, ChartMetric metric, int width, int height) {
  QImage image = blank(width, height);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  double top = 0.0;
  for (const PolicySpread& c : chart.cells) {
    const Spread& s = metric == ChartMetric::Time ? c.time_s : c.opt;
    top = std::max(top, s.mean + s.stddev);
  }
  const Frame f = drawAxes(
      p, image, top,
      QString("%1 per policy and tier, mean ± standard deviation").arg(metricName(metric)));
  const double group_w =
      f.plot.width() / static_cast<double>(std::max<std::size_t>(1, chart.groups.size()));
  const double bar_w =
      group_w * 0.8 / static_cast<double>(std::max<std::size_t>(1, chart.policies.size()));
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double x0 = f.plot.left() + static_cast<double>(g) * group_w + group_w * 0.1;
    p.setPen(Qt::black);
    p.drawText(
        QRectF(f.plot.left() + static_cast<double>(g) * group_w, f.plot.bottom() + 2, group_w, 18),
        Qt::AlignCenter, QString::fromStdString(chart.groups[g]));
    for (std::size_t k = 0; k < chart.policies.size(); ++k) {
      const PolicySpread* c = chart.find(chart.groups[g], chart.policies[k]);
      if (!c) continue;
      const Spread& s = metric == ChartMetric::Time ? c->time_s : c->opt;
      const QRectF bar(x0 + static_cast<double>(k) * bar_w + 1, f.y(s.mean), bar_w - 2,
                       f.plot.bottom() - f.y(s.mean));
      p.fillRect(bar, policyColour(chart.policies[k], k));
      if (s.count > 1) {
        const double cx = bar.center().x();
        p.setPen(QPen(Qt::black, 1.5));
        p.drawLine(QPointF(cx, f.y(std::max(0.0, s.mean - s.stddev))),
                   QPointF(cx, f.y(s.mean + s.stddev)));
        p.drawLine(QPointF(cx - 4, f.y(s.mean + s.stddev)),
                   QPointF(cx + 4, f.y(s.mean + s.stddev)));
      }
    }
  }
  drawLegend(p, image, chart.policies);
  return image;
}

QImage drawOverDays(const std::vector<PolicyDays>& days, ChartMetric metric, int width,
                    int height) {
  QImage image = blank(width, height);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  double top = 0.0;
  std::int64_t first = 0, last = 0;
  bool any = false;
  std::vector<std::string> policies;
  for (const PolicyDays& d : days) {
    policies.push_back(d.policy);
    for (const RunPoint& r : d.runs) {
      top = std::max(top, valueOf(r, metric));
      first = any ? std::min(first, r.started_ms) : r.started_ms;
      last = any ? std::max(last, r.started_ms) : r.started_ms;
      any = true;
    }
  }
  const Frame f =
      drawAxes(p, image, top,
               QString("%1 over the days: each run, and each day's mean").arg(metricName(metric)));
  const double span = std::max<double>(static_cast<double>(last - first), 3600e3);
  const auto x = [&](std::int64_t ms) {
    return f.plot.left() + (static_cast<double>(ms - first) / span) * f.plot.width();
  };
  p.setPen(Qt::black);
  const auto date = [](std::int64_t ms) {
    return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString("yyyy-MM-dd hh:mm");
  };
  if (any) {
    p.drawText(QRectF(f.plot.left(), f.plot.bottom() + 2, 200, 18), Qt::AlignLeft, date(first));
    p.drawText(QRectF(f.plot.right() - 200, f.plot.bottom() + 2, 200, 18), Qt::AlignRight,
               date(first + static_cast<std::int64_t>(span)));
  }
  for (std::size_t k = 0; k < days.size(); ++k) {
    const QColor c = policyColour(days[k].policy, k);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(c.red(), c.green(), c.blue(), 110));
    for (const std::size_t i : thinForDrawing(days[k].runs, metric, 400)) {
      const RunPoint& r = days[k].runs[i];
      p.drawEllipse(QPointF(x(r.started_ms), f.y(valueOf(r, metric))), 3.0, 3.0);
    }
    p.setPen(QPen(c, 2.0));
    p.setBrush(c);
    QPointF previous;
    for (std::size_t i = 0; i < days[k].days.size(); ++i) {
      const DayMean& m = days[k].days[i];
      const QPointF at(x(std::clamp(m.noon_ms, first, first + static_cast<std::int64_t>(span))),
                       f.y(metric == ChartMetric::Time ? m.time_s : m.opt));
      if (i > 0) p.drawLine(previous, at);
      p.drawRect(QRectF(at.x() - 3, at.y() - 3, 6, 6));
      previous = at;
    }
  }
  drawLegend(p, image, policies);
  return image;
}

QImage drawTimeline(const std::vector<TimelineAction>& timeline, int width, int height) {
  QImage image = blank(width, height);
  QPainter p(&image);
  double end = 1.0;
  for (const TimelineAction& a : timeline) end = std::max(end, a.started_s + a.measured_s);
  const QRectF band(10, 10, width - 20, height - 40);
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const TimelineAction& a = timeline[i];
    if (a.decided_by == "skipped") continue;
    const double x0 = band.left() + a.started_s / end * band.width();
    const double w = std::max(2.0, a.measured_s / end * band.width());
    const QColor c = outcomeColour(a.outcome);
    p.fillRect(QRectF(x0, band.top(), w - 1, band.height()), c);
    p.setPen(Qt::white);
    p.drawText(QRectF(x0, band.top(), w - 1, band.height()), Qt::AlignCenter,
               QString::number(i + 1));
  }
  p.setPen(Qt::black);
  p.drawText(
      QRectF(10, height - 26, width - 20, 20), Qt::AlignLeft,
      QString("0 s ... %1 s of actions; green succeeded, amber failed or closed empty, red stopped")
          .arg(end, 0, 'f', 1));
  return image;
}

}  // namespace busboy
