// The Replay dock: back and forward through a past run's decisions, a timeline to scrub, what
// the step could not show, the current detector re-run on the step's frame, and the way out.
// It shows the controller's state and forwards the operator's choices.
#pragma once

#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QWidget>

#include "replay_controller.h"

namespace busboy {

class ReplayBar : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayBar(ReplayController& replay, QWidget* parent = nullptr);

  QPushButton* previousButton() const { return previous_; }
  QPushButton* nextButton() const { return next_; }
  QPushButton* rerunButton() const { return rerun_; }
  QPushButton* closeButton() const { return close_; }
  QSlider* timeline() const { return timeline_; }
  QString stepText() const { return step_->text(); }
  QString notes() const { return notes_->toPlainText(); }

 signals:
  void closeRequested();

 private:
  void refresh();

  ReplayController& replay_;
  QPushButton* previous_;
  QPushButton* next_;
  QSlider* timeline_;
  QLabel* step_;
  QPushButton* rerun_;
  QPushButton* close_;
  QPlainTextEdit* notes_;
};

}  // namespace busboy
