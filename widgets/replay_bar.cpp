#include "replay_bar.h"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace busboy {

ReplayBar::ReplayBar(ReplayController& replay, QWidget* parent)
    : QWidget(parent),
      replay_(replay),
      previous_(new QPushButton(tr("◀ Previous"), this)),
      next_(new QPushButton(tr("Next ▶"), this)),
      timeline_(new QSlider(Qt::Horizontal, this)),
      step_(new QLabel(this)),
      rerun_(new QPushButton(tr("Re-run perception"), this)),
      close_(new QPushButton(tr("End replay"), this)),
      notes_(new QPlainTextEdit(this)) {
  previous_->setObjectName("replayPrevious");
  next_->setObjectName("replayNext");
  timeline_->setObjectName("replayTimeline");
  rerun_->setObjectName("replayRerun");
  close_->setObjectName("replayClose");
  previous_->setToolTip(tr("The decision before (Alt+Left)"));
  next_->setToolTip(tr("The decision after (Alt+Right)"));
  previous_->setShortcut(QKeySequence("Alt+Left"));
  next_->setShortcut(QKeySequence("Alt+Right"));
  rerun_->setToolTip(
      tr("Run the current detector on this frame and compare with what was recorded"));
  timeline_->setToolTip(tr("Scrub through the run's decisions"));
  timeline_->setPageStep(1);
  timeline_->setTickPosition(QSlider::TicksBelow);
  timeline_->setMinimumWidth(80);
  step_->setSizePolicy(QSizePolicy::Ignored,
                       QSizePolicy::Preferred);  // gives way when the dock is narrow
  notes_->setReadOnly(true);
  notes_->setMaximumBlockCount(200);
  notes_->setPlaceholderText(tr("Nothing is sent to any device while replaying."));
  auto* row = new QHBoxLayout;
  row->addWidget(previous_);
  row->addWidget(timeline_, 1);
  row->addWidget(next_);
  auto* second = new QHBoxLayout;
  second->addWidget(step_, 1);
  second->addWidget(rerun_);
  second->addWidget(close_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addLayout(second);
  layout->addWidget(notes_, 1);
  connect(previous_, &QPushButton::clicked, this, [this] { replay_.show(replay_.step() - 1); });
  connect(next_, &QPushButton::clicked, this, [this] { replay_.show(replay_.step() + 1); });
  connect(timeline_, &QSlider::valueChanged, this, [this](int value) { replay_.show(value); });
  connect(rerun_, &QPushButton::clicked, this, [this] { replay_.rerunPerception(); });
  connect(close_, &QPushButton::clicked, this, &ReplayBar::closeRequested);
  connect(&replay_, &ReplayController::changed, this, &ReplayBar::refresh);
  refresh();
}

void ReplayBar::refresh() {
  const bool on = replay_.active();
  const int n = replay_.count();
  {
    const QSignalBlocker block(timeline_);
    timeline_->setRange(0, std::max(0, n - 1));
    timeline_->setValue(replay_.step());
  }
  previous_->setEnabled(on && replay_.step() > 0);
  next_->setEnabled(on && replay_.step() + 1 < n);
  timeline_->setEnabled(on && n > 1);
  rerun_->setEnabled(on && replay_.sighting() && replay_.sighting()->frame);
  close_->setEnabled(on);
  if (!on) {
    step_->setText(tr("no replay"));
    notes_->clear();
    return;
  }
  step_->setText(tr("action %1 of %2%3")
                     .arg(replay_.step() + 1)
                     .arg(n)
                     .arg(replay_.frameLoading() ? tr(", reading the frame") : QString()));
  QStringList lines;
  lines << tr("Replaying run %1: nothing is sent to any device.").arg(replay_.record().run.id);
  for (const std::string& p : replay_.current().problems) lines << QString::fromStdString(p);
  if (!replay_.rerunLines().empty()) {
    lines << tr("Perception re-run on this frame:");
    for (const std::string& l : replay_.rerunLines()) lines << "  " + QString::fromStdString(l);
  }
  notes_->setPlainText(lines.join('\n'));
}

}  // namespace busboy
