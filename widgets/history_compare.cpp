#include "history_compare.h"

#include <algorithm>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QHelpEvent>
#include <QLabel>
#include <QPainter>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QToolTip>
#include <QVBoxLayout>

#include "common/format.h"
#include "outcome_colours.h"
#include "qt_text.h"
#include "read_only_table.h"

namespace busboy {
namespace {

constexpr int kLabelWidth = 70;  // px left of the lanes for "run 12"
constexpr int kLaneHeight = 26;
constexpr int kAxisHeight = 18;

}  // namespace

CompareTimelines::CompareTimelines(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(kAxisHeight + 2 * kLaneHeight);
  setToolTip(tr(
      "Each run's actions on one time scale: green succeeded, amber failed or closed empty, grey skipped, "
      "red stopped"));
}

void CompareTimelines::setComparison(const RunComparison& comparison) {
  comparison_ = comparison;
  setMinimumHeight(sizeHint().height());  // every run's lane, whatever the splitter does
  updateGeometry();
  update();
}

QSize CompareTimelines::sizeHint() const {
  return {700,
          kAxisHeight +
              kLaneHeight * static_cast<int>(std::max<std::size_t>(2, comparison_.runs.size())) +
              4};
}

QRectF CompareTimelines::laneOf(std::size_t run) const {
  return QRectF(kLabelWidth, kAxisHeight + kLaneHeight * static_cast<double>(run),
                width() - kLabelWidth - 8, kLaneHeight);
}

QRectF CompareTimelines::barOf(std::size_t run, const TimelineAction& a) const {
  const QRectF lane = laneOf(run);
  const double scale = comparison_.longest_s > 0.0 ? lane.width() / comparison_.longest_s : 0.0;
  // A skip takes no time; it is drawn as a thin mark so it can be seen and hovered.
  return QRectF(lane.left() + a.started_s * scale, lane.top() + 3,
                std::max(2.0, a.measured_s * scale - 1.0), lane.height() - 6);
}

void CompareTimelines::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  painter.setPen(palette().color(QPalette::Text));
  // The time axis: a tick every tenth of the longest run.
  const QRectF first = laneOf(0);
  for (int t = 0; t <= 10; ++t) {
    const double x = first.left() + first.width() * t / 10.0;
    painter.drawLine(QPointF(x, kAxisHeight - 4), QPointF(x, kAxisHeight));
    if (t % 2 == 0) {
      // The labels stay inside the widget: the last one ends at the axis' end.
      const double left = std::min(x - 30.0, width() - 62.0);
      painter.drawText(QRectF(left, 0, 60, kAxisHeight - 4), Qt::AlignCenter,
                       secondsText(comparison_.longest_s * t / 10.0));
    }
  }
  for (std::size_t r = 0; r < comparison_.runs.size(); ++r) {
    const QRectF lane = laneOf(r);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(QRectF(4, lane.top(), kLabelWidth - 8, lane.height()),
                     Qt::AlignVCenter | Qt::AlignLeft, tr("run %1").arg(comparison_.runs[r]));
    painter.fillRect(lane, palette().alternateBase());
    for (const TimelineAction& a : comparison_.timelines[r]) {
      const QRectF bar = barOf(r, a);
      painter.fillRect(bar, outcomeColour(a.outcome));
      if (bar.width() > 28) {
        painter.setPen(Qt::white);
        painter.drawText(bar, Qt::AlignCenter, QString::fromStdString(a.kind));
      }
    }
  }
}

QString CompareTimelines::describeAt(const QPoint& pos) const {
  for (std::size_t r = 0; r < comparison_.runs.size(); ++r) {
    for (const TimelineAction& a : comparison_.timelines[r]) {
      if (!barOf(r, a).adjusted(-1, 0, 1, 0).contains(pos)) continue;
      return tr("run %1, #%2 %3 at %4 for %5: %6\n%7")
          .arg(comparison_.runs[r])
          .arg(a.row + 1)
          .arg(QString::fromStdString(a.kind), secondsText(a.started_s), secondsText(a.measured_s),
               QString::fromStdString(a.outcome), QString::fromStdString(a.action));
    }
  }
  return {};
}

bool CompareTimelines::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    const QString text = describeAt(help->pos());
    if (text.isEmpty()) {
      QToolTip::showText(help->globalPos(), toolTip(), this);
    } else {
      QToolTip::showText(help->globalPos(), text, this);
    }
    return true;
  }
  return QWidget::event(event);
}

HistoryCompareDialog::HistoryCompareDialog(RunComparison comparison, QWidget* parent)
    : QDialog(parent),
      comparison_(std::move(comparison)),
      metrics_(new QTableWidget(this)),
      timelines_(new CompareTimelines(this)) {
  setWindowTitle(tr("Compare %1 runs").arg(comparison_.runs.size()));
  setObjectName("historyCompareDialog");
  const int runs = static_cast<int>(comparison_.runs.size());
  QStringList headers;
  for (const std::int64_t id : comparison_.runs) headers << tr("run %1").arg(id);

  metrics_->setColumnCount(runs);
  metrics_->setHorizontalHeaderLabels(headers);
  metrics_->setRowCount(
      static_cast<int>(comparison_.metrics.size() + comparison_.primitives.size()));
  metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  metrics_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  QStringList rows;
  int row = 0;
  for (const ComparisonRow& m : comparison_.metrics) {
    rows << QString::fromStdString(m.name);
    for (int c = 0; c < runs; ++c)
      metrics_->setItem(
          row, c,
          new QTableWidgetItem(QString::fromStdString(m.values[static_cast<std::size_t>(c)])));
    ++row;
  }
  for (const CountRow& p : comparison_.primitives) {
    rows << tr("%1 actions").arg(QString::fromStdString(p.name));
    for (int c = 0; c < runs; ++c) {
      auto* item = new QTableWidgetItem(QString::number(p.counts[static_cast<std::size_t>(c)]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      metrics_->setItem(row, c, item);
    }
    ++row;
  }
  metrics_->setVerticalHeaderLabels(rows);

  timelines_->setComparison(comparison_);
  auto* per_run = new QWidget(this);
  auto* columns = new QHBoxLayout(per_run);
  columns->setContentsMargins(0, 0, 0, 0);
  for (int c = 0; c < runs; ++c) {
    const std::vector<TimelineAction>& timeline =
        comparison_.timelines[static_cast<std::size_t>(c)];
    QTableWidget* t = readOnlyTable(
        {tr("#"), tr("Start"), tr("Took"), tr("Kind"), tr("Outcome"), tr("Decided")},
        tr("Run %1's actions in order").arg(comparison_.runs[static_cast<std::size_t>(c)]),
        per_run);
    t->setRowCount(static_cast<int>(timeline.size()));
    for (int i = 0; i < static_cast<int>(timeline.size()); ++i) {
      const TimelineAction& a = timeline[static_cast<std::size_t>(i)];
      const QStringList cells = {
          QString::number(a.row + 1),        secondsText(a.started_s),
          secondsText(a.measured_s),         QString::fromStdString(a.kind),
          QString::fromStdString(a.outcome), QString::fromStdString(a.decided_by)};
      for (int k = 0; k < cells.size(); ++k) t->setItem(i, k, new QTableWidgetItem(cells[k]));
      t->item(i, 4)->setForeground(outcomeColour(a.outcome));
    }
    auto* column = new QVBoxLayout;
    column->addWidget(new QLabel(headers[c], per_run));
    column->addWidget(t);
    columns->addLayout(column);
    actions_.push_back(t);
  }
  auto* timeline_page = new QSplitter(Qt::Vertical, this);
  timeline_page->addWidget(timelines_);
  timeline_page->addWidget(per_run);
  timeline_page->setStretchFactor(1, 1);

  auto* tabs = new QTabWidget(this);
  tabs->addTab(metrics_, tr("Metrics"));
  tabs->addTab(timeline_page, tr("Timelines"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tabs);
  resize(std::max(600, 220 * runs + 200), 640);
}

}  // namespace busboy
