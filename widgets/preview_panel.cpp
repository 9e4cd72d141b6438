#include "preview_panel.h"

#include <QDateTime>
#include <QHeaderView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "common/format.h"
#include "planning/policy.h"
#include "qt_text.h"
#include "read_only_table.h"

namespace busboy {

PreviewPanel::PreviewPanel(QWidget* parent)
    : QWidget(parent),
      status_(new QLabel(this)),
      table_(readOnlyTable(
          {tr("Policy"), tr("Time"), tr("Trips"), tr("OpT"), tr("Clears")},
          tr("Each policy simulated to the end from the table as perceived now, with noise off"),
          this)) {
  status_->setWordWrap(true);
  status_->setText(tr("Load a table to see what each policy would do with it"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  connect(&watcher_, &QFutureWatcher<std::vector<PolicyPreview>>::finished, this,
          [this] { finished(); });
}

PreviewPanel::~PreviewPanel() { watcher_.waitForFinished(); }

void PreviewPanel::compute(PreviewInput input) {
  if (!input.time_model || !input.model) return;
  if (watcher_.isRunning()) {
    queued_ = std::move(input);  // the latest table wins; it starts when this one ends
    return;
  }
  start(std::move(input));
}

void PreviewPanel::start(PreviewInput input) {
  chosen_ = input.chosen;
  status_->setText(tr("Simulating every policy on %1 items...").arg(input.table.itemCount()));
  started_ms_ = QDateTime::currentMSecsSinceEpoch();
  // The input moves into the task, which owns what it reads (the time model by shared pointer).
  watcher_.setFuture(QtConcurrent::run([in = std::move(input)] {
    const std::span<const std::string_view> names = policyNames();
    return previewPolicies(in.table, names, *in.time_model, *in.model, in.seed, in.drop_penalty_s);
  }));
}

void PreviewPanel::finished() {
  const qint64 ms = QDateTime::currentMSecsSinceEpoch() - started_ms_;
  ++computations_;
  std::vector<PolicyPreview> rows;
  try {
    rows = watcher_.result();
  } catch (const std::exception& e) {
    status_->setText(tr("Cannot simulate the policies: %1").arg(e.what()));
  }
  if (!rows.empty()) {
    table_->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      const PolicyPreview& r = rows[static_cast<std::size_t>(i)];
      const QStringList cells = {
          QString::fromStdString(r.policy) + (r.policy == chosen_ ? tr(" (chosen)") : QString()),
          secondsText(r.time_s), QString::number(r.trips),
          QString::fromStdString(formatFixed(r.opt, 2)), r.cleared ? tr("yes") : tr("no")};
      for (int c = 0; c < cells.size(); ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
    status_->setText(
        tr("The table as perceived now, every policy simulated to the end with noise off (%1 ms)")
            .arg(ms));
  }
  emit computed();
  if (queued_) {
    PreviewInput next = std::move(*queued_);
    queued_.reset();
    start(std::move(next));
  }
}

}  // namespace busboy
