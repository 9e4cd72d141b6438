// The Plan dock: the policy and its parameters, the mode, the speed slider, the action on offer
// in words with its reason and predicted time, the remaining plan (consolidate) with its totals,
// and the run's buttons, each enabled as console/run_presenter.h says. It forwards what the
// operator does as signals and decides nothing.
#pragma once

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTreeWidget>
#include <QWidget>

#include "run_presenter.h"

namespace busboy {

struct PolicyChoice {
  std::string policy;
  double bin_delay_s = 0.0;
  double drop_penalty_s = 60.0;
  std::uint64_t seed = 1;
  RunMode mode = RunMode::Step;
  double speed_fraction = 1.0;
};

class PlanPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlanPanel(QWidget* parent = nullptr);

  void apply(const RunPresentation& shown);
  PolicyChoice choice() const;
  void setChoice(const PolicyChoice& choice);
  void setSeed(std::uint64_t seed);

  QPushButton* startButton() const { return start_; }
  QPushButton* nextButton() const { return next_; }
  QPushButton* approveButton() const { return approve_; }
  QPushButton* skipButton() const { return skip_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* abortButton() const { return abort_; }
  QTreeWidget* planList() const { return plan_; }
  QString offeredText() const { return offered_->text(); }
  QString planSummary() const { return summary_->text(); }

 signals:
  void startRequested();
  void controlRequested(RunControl control);
  void modeChanged(RunMode mode);
  void speedChanged(double fraction);
  void choiceChanged();  // the policy or a parameter: "Before choosing" follows it

 private:
  QComboBox* policy_;
  QDoubleSpinBox* bin_delay_;
  QDoubleSpinBox* drop_penalty_;
  QSpinBox* seed_;
  QComboBox* mode_;
  QSlider* speed_;
  QLabel* speed_label_;
  QLabel* state_;
  QGroupBox* offered_box_;
  QLabel* offered_;
  QLabel* reason_;
  QLabel* predicted_;
  QTreeWidget* plan_;
  QLabel* summary_;
  QPushButton* start_;
  QPushButton* next_;
  QPushButton* approve_;
  QPushButton* skip_;
  QPushButton* pause_;
  QPushButton* abort_;
  bool pause_is_resume_ = false;
};

}  // namespace busboy
