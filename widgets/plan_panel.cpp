#include "plan_panel.h"

#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "common/format.h"
#include "planning/policy.h"
#include "qt_text.h"

namespace busboy {
namespace {

QLabel* wrappingLabel(QWidget* parent) {
  auto* l = new QLabel(parent);
  l->setWordWrap(true);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

QPushButton* button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  return b;
}

}  // namespace

PlanPanel::PlanPanel(QWidget* parent) : QWidget(parent) {
  policy_ = new QComboBox(this);
  for (const std::string_view name : policyNames())
    policy_->addItem(QString::fromUtf8(name.data(), static_cast<int>(name.size())));
  policy_->setCurrentText("consolidate");
  policy_->setToolTip(tr(
      "random, pull, stack: the paper's policies; consolidate: plans the whole table for the least expected time"));
  bin_delay_ = new QDoubleSpinBox(this);
  bin_delay_->setRange(0.0, 120.0);
  bin_delay_->setSuffix(" s");
  bin_delay_->setToolTip(
      tr("Extra time each way to the bin on every trip (the paper's bin delay)"));
  drop_penalty_ = new QDoubleSpinBox(this);
  drop_penalty_->setRange(0.0, 3600.0);
  drop_penalty_->setValue(60.0);
  drop_penalty_->setSuffix(" s");
  drop_penalty_->setToolTip(tr("What consolidate counts an item dropped off the table as costing"));
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 2147483647);
  seed_->setValue(1);
  seed_->setToolTip(tr(
      "Seed of the run's outcomes, camera noise and the policy's choices (busboy-eval's --seed)"));
  mode_ = new QComboBox(this);
  mode_->addItem(tr("Step"), static_cast<int>(RunMode::Step));
  mode_->addItem(tr("Approve"), static_cast<int>(RunMode::Approve));
  mode_->addItem(tr("Auto"), static_cast<int>(RunMode::Auto));
  mode_->setToolTip(tr(
      "Step: press Next before each action. Approve: approve or skip each action. Auto: go on alone"));
  speed_ = new QSlider(Qt::Horizontal, this);
  speed_->setRange(5, 100);
  speed_->setValue(100);
  speed_->setToolTip(tr("The arm's speed, as a fraction of the planned speed"));
  speed_label_ = new QLabel("100%", this);

  auto* form = new QFormLayout;
  form->addRow(tr("Policy"), policy_);
  form->addRow(tr("Bin delay"), bin_delay_);
  form->addRow(tr("Drop penalty"), drop_penalty_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Mode"), mode_);
  auto* speed_row = new QHBoxLayout;
  speed_row->addWidget(speed_, 1);
  speed_row->addWidget(speed_label_);
  form->addRow(tr("Speed"), speed_row);

  start_ = button(tr("Start"), tr("Start a run on the table in front of the cell"), this);
  next_ = button(tr("Next"), tr("Step mode: execute the action on offer (Space)"), this);
  approve_ = button(tr("Approve"), tr("Approve mode: execute the action on offer (Space)"), this);
  skip_ =
      button(tr("Skip"),
             tr("Approve mode: do not execute this action; ask the policy for another (S)"), this);
  pause_ = button(tr("Pause"), tr("Pause at once (the arm holds) or resume (P)"), this);
  abort_ = button(tr("Abort"), tr("End the run now; the arm stops (Ctrl+Shift+A)"), this);
  for (QPushButton* b : {start_, next_, approve_, skip_, pause_, abort_})
    b->setObjectName(b->text().toLower() + "Button");
  auto* buttons = new QGridLayout;
  buttons->addWidget(start_, 0, 0);
  buttons->addWidget(next_, 0, 1);
  buttons->addWidget(approve_, 0, 2);
  buttons->addWidget(skip_, 1, 0);
  buttons->addWidget(pause_, 1, 1);
  buttons->addWidget(abort_, 1, 2);

  state_ = wrappingLabel(this);
  state_->setObjectName("stateLine");
  QFont bold = state_->font();
  bold.setBold(true);
  state_->setFont(bold);
  offered_ = wrappingLabel(this);
  reason_ = wrappingLabel(this);
  predicted_ = wrappingLabel(this);
  auto* next_box = new QGroupBox(tr("Next action"), this);
  offered_box_ = next_box;
  auto* next_layout = new QVBoxLayout(next_box);
  next_layout->addWidget(offered_);
  next_layout->addWidget(reason_);
  next_layout->addWidget(predicted_);

  plan_ = new QTreeWidget(this);
  plan_->setColumnCount(5);
  plan_->setHeaderLabels({tr("#"), tr("Action"), tr("Kind"), tr("Expected"), tr("Binned")});
  plan_->setRootIsDecorated(false);
  plan_->setToolTip(
      tr("Consolidate's remaining plan, first step first, with each step's expected time"));
  plan_->header()->setSectionResizeMode(1, QHeaderView::Stretch);
  plan_->header()->setStretchLastSection(false);
  summary_ = wrappingLabel(this);
  auto* plan_box = new QGroupBox(tr("Remaining plan"), this);
  auto* plan_layout = new QVBoxLayout(plan_box);
  plan_layout->addWidget(plan_, 1);
  plan_layout->addWidget(summary_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(state_);
  layout->addWidget(next_box);
  layout->addWidget(plan_box, 1);

  connect(start_, &QPushButton::clicked, this, &PlanPanel::startRequested);
  connect(next_, &QPushButton::clicked, this, [this] { emit controlRequested(RunControl::Next); });
  connect(approve_, &QPushButton::clicked, this,
          [this] { emit controlRequested(RunControl::Approve); });
  connect(skip_, &QPushButton::clicked, this, [this] { emit controlRequested(RunControl::Skip); });
  connect(pause_, &QPushButton::clicked, this, [this] {
    emit controlRequested(pause_is_resume_ ? RunControl::Resume : RunControl::Pause);
  });
  connect(abort_, &QPushButton::clicked, this,
          [this] { emit controlRequested(RunControl::Abort); });
  connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { emit modeChanged(static_cast<RunMode>(mode_->currentData().toInt())); });
  connect(speed_, &QSlider::valueChanged, this, [this](int v) {
    speed_label_->setText(QString("%1%").arg(v));
    emit speedChanged(v / 100.0);
  });
  connect(policy_, &QComboBox::currentTextChanged, this, &PlanPanel::choiceChanged);
  connect(bin_delay_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &PlanPanel::choiceChanged);
  connect(drop_penalty_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &PlanPanel::choiceChanged);
  apply(present(std::nullopt));
}

void PlanPanel::apply(const RunPresentation& shown) {
  const ButtonStates& b = shown.buttons;
  offered_box_->setTitle(QString::fromStdString(shown.offered_title));
  start_->setEnabled(b.start);
  next_->setEnabled(b.next);
  approve_->setEnabled(b.approve);
  skip_->setEnabled(b.skip);
  pause_->setEnabled(b.pause_resume);
  pause_->setText(QString::fromStdString(b.pause_resume_label));
  pause_is_resume_ = b.pause_resume_label == "Resume";
  abort_->setEnabled(b.abort);
  // A run's policy is fixed while it goes on; its mode and speed are not.
  for (QWidget* w : std::initializer_list<QWidget*>{policy_, bin_delay_, drop_penalty_, seed_})
    w->setEnabled(b.start);
  state_->setText(QString::fromStdString(shown.state_line));
  offered_->setText(shown.offered.empty() ? tr("(none)") : QString::fromStdString(shown.offered));
  reason_->setText(shown.reason.empty() ? QString()
                                        : tr("Why: %1").arg(QString::fromStdString(shown.reason)));
  predicted_->setText(QString::fromStdString(shown.predicted));
  plan_->clear();
  for (const PlanRow& row : shown.plan) {
    auto* item = new QTreeWidgetItem(plan_);
    item->setText(0, QString::number(row.number));
    item->setText(1, QString::fromStdString(row.action));
    item->setToolTip(1, QString::fromStdString(row.action));
    item->setText(2, QString::fromStdString(row.kind));
    item->setText(3, secondsText(row.expected_s));
    item->setText(4, QString::number(row.binned));
  }
  summary_->setText(QString::fromStdString(shown.plan_summary));
}

PolicyChoice PlanPanel::choice() const {
  return PolicyChoice{policy_->currentText().toStdString(),
                      bin_delay_->value(),
                      drop_penalty_->value(),
                      static_cast<std::uint64_t>(seed_->value()),
                      static_cast<RunMode>(mode_->currentData().toInt()),
                      speed_->value() / 100.0};
}

void PlanPanel::setChoice(const PolicyChoice& c) {
  policy_->setCurrentText(QString::fromStdString(c.policy));
  bin_delay_->setValue(c.bin_delay_s);
  drop_penalty_->setValue(c.drop_penalty_s);
  setSeed(c.seed);
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(c.mode)));
  speed_->setValue(static_cast<int>(std::lround(c.speed_fraction * 100.0)));
}

void PlanPanel::setSeed(std::uint64_t seed) {
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(seed, 2147483647)));
}

}  // namespace busboy
