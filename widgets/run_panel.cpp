#include "run_panel.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QPainter>
#include <QVBoxLayout>

#include "common/format.h"
#include "outcome_colours.h"
#include "qt_text.h"
#include "read_only_table.h"

namespace busboy {

TimelineStrip::TimelineStrip(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(22);
  setToolTip(tr(
      "Each action as wide as it took: green succeeded, amber failed or closed empty, red stopped"));
}

void TimelineStrip::setRows(std::vector<TimelineRow> rows) {
  rows_ = std::move(rows);
  update();
}

void TimelineStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  double total = 0.0;
  for (const TimelineRow& r : rows_) total += std::max(r.measured_s, 0.1);
  if (total <= 0.0) return;
  double x = 0.0;
  for (const TimelineRow& r : rows_) {
    const double w = width() * std::max(r.measured_s, 0.1) / total;
    const QRectF seg(x, 2, std::max(1.0, w - 1.0), height() - 4);
    painter.fillRect(seg, outcomeColour(r.outcome));
    if (w > 18) {
      painter.setPen(Qt::white);
      painter.drawText(seg, Qt::AlignCenter, QString::number(r.number));
    }
    x += w;
  }
}

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent),
      strip_(new TimelineStrip(this)),
      table_(readOnlyTable(
          {tr("#"), tr("Action"), tr("Decided"), tr("Predicted"), tr("Measured"), tr("Outcome")},
          tr("Every action of the run: how it was let through, its predicted and measured time, its outcome"),
          this)) {
  auto* grid = new QGridLayout;
  const QStringList names = {tr("elapsed"), tr("time"), tr("actions"),  tr("trips"),
                             tr("binned"),  tr("OpT"),  tr("failures"), tr("left")};
  const QStringList tips = {tr("Wall clock since the start, pauses and waits included"),
                            tr("The actions' measured time, as busboy-eval reports it"),
                            tr("Actions executed"),
                            tr("Trips to the bin"),
                            tr("Items that reached the bin"),
                            tr("Objects per trip: binned / trips"),
                            tr("Items dropped, and at the end those left on the table"),
                            tr("Items on the table as last perceived")};
  for (int i = 0; i < names.size(); ++i) {
    auto* title = new QLabel(names[i], this);
    auto* value = new QLabel("-", this);
    QFont big = value->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    value->setFont(big);
    value->setToolTip(tips[i]);
    title->setToolTip(tips[i]);
    grid->addWidget(title, 0, i);
    grid->addWidget(value, 1, i);
    figures_.emplace_back(names[i].toLower(), value);
  }
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid);
  layout->addWidget(strip_);
  layout->addWidget(table_, 1);
}

void RunPanel::apply(const RunPresentation& shown) {
  const RunFigures& f = shown.figures;
  const QStringList values = {QString::fromStdString(formatDuration(f.elapsed_s)),
                              secondsText(f.time_s),
                              QString::number(f.actions),
                              QString::number(f.trips),
                              QString::number(f.binned),
                              QString::fromStdString(formatFixed(f.opt, 2)),
                              QString::number(f.failures),
                              QString::number(f.left)};
  for (std::size_t i = 0; i < figures_.size(); ++i)
    figures_[i].second->setText(values[static_cast<int>(i)]);
  strip_->setRows(shown.timeline);
  if (table_->rowCount() == static_cast<int>(shown.timeline.size())) return;
  table_->setRowCount(static_cast<int>(shown.timeline.size()));
  for (int i = 0; i < static_cast<int>(shown.timeline.size()); ++i) {
    const TimelineRow& r = shown.timeline[static_cast<std::size_t>(i)];
    const QStringList cells = {QString::number(r.number),
                               QString::fromStdString(r.kind),
                               QString::fromStdString(r.decided_by),
                               r.predicted_s ? secondsText(*r.predicted_s) : QString("-"),
                               secondsText(r.measured_s),
                               QString::fromStdString(r.outcome)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
    table_->item(i, 5)->setForeground(outcomeColour(r.outcome));
  }
  table_->scrollToBottom();
}

QString RunPanel::figure(const QString& name) const {
  for (const auto& [n, label] : figures_) {
    if (n == name.toLower()) return label->text();
  }
  return {};
}

}  // namespace busboy
