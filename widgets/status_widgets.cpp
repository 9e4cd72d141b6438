#include "status_widgets.h"

#include <QHBoxLayout>

namespace busboy {
namespace {

QString styleFor(DeviceHealth health) {
  switch (health) {
    case DeviceHealth::Absent: return "QLabel { color: palette(mid); padding: 0 6px; }";
    case DeviceHealth::Ok: return "QLabel { color: #2e9e4f; padding: 0 6px; }";
    case DeviceHealth::Busy: return "QLabel { color: #2a7fd4; padding: 0 6px; }";
    case DeviceHealth::Warning: return "QLabel { color: #c98a00; padding: 0 6px; }";
    case DeviceHealth::Fault:
      return "QLabel { color: white; background: #c62828; padding: 0 6px; }";
  }
  return {};
}

void show(QLabel* label, const DeviceLine& line) {
  label->setText(QString::fromStdString(line.text));
  label->setStyleSheet(styleFor(line.health));
}

}  // namespace

DeviceIndicators::DeviceIndicators(QStatusBar* bar) : QObject(bar) {
  const auto make = [&](const QString& tip) {
    auto* l = new QLabel(bar);
    l->setToolTip(tip);
    bar->addPermanentWidget(l);
    return l;
  };
  arm_ = make(tr("The arm: its connection and state"));
  gripper_ = make(tr("The gripper: its connection, activation and what the fingers met"));
  camera_ = make(tr("The camera: its connection and state"));
  robot_ = make(tr("The robot's mode (power, brakes, program)"));
  safety_ = make(tr("The robot's safety mode: a protective or emergency stop shows here"));
  apply(reportBeforeFirstRun());
}

void DeviceIndicators::apply(const DeviceReport& r) {
  show(arm_, r.arm);
  show(gripper_, r.gripper);
  show(camera_, r.camera);
  show(robot_, r.robot_mode);
  show(safety_, r.safety_mode);
}

QString DeviceIndicators::text() const {
  return QStringList{arm_->text(), gripper_->text(), camera_->text(), robot_->text(),
                     safety_->text()}
      .join(" | ");
}

FaultBanner::FaultBanner(QWidget* parent)
    : QFrame(parent),
      text_(new QLabel(this)),
      acknowledge_(new QPushButton(tr("Acknowledge"), this)) {
  setObjectName("faultBanner");
  setNotice(false);
  text_->setWordWrap(true);
  acknowledge_->setToolTip(tr(
      "You have seen the fault: the devices' faults are reset and the run pauses; Resume goes on"));
  acknowledge_->setObjectName("acknowledgeButton");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 6, 10, 6);
  layout->addWidget(text_, 1);
  layout->addWidget(acknowledge_);
  connect(acknowledge_, &QPushButton::clicked, this, &FaultBanner::acknowledged);
  // Room for three lines of the message: the docks around it must not squeeze it shut.
  setMinimumHeight(3 * fontMetrics().height() + 16);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  setVisible(false);
}

void FaultBanner::setNotice(bool notice) {
  if (notice == notice_) return;
  notice_ = notice;
  setStyleSheet(
      notice
          ? "#faultBanner { background: #1565c0; } #faultBanner QLabel { color: white; font-weight: bold; }"
          : "#faultBanner { background: #b71c1c; } #faultBanner QLabel { color: white; font-weight: bold; }");
  acknowledge_->setVisible(!notice);
}

void FaultBanner::notice(const std::string& text) {
  setNotice(true);
  setVisible(true);
  text_->setText(QString::fromStdString(text));
}

void FaultBanner::apply(const std::optional<std::string>& banner, bool can_acknowledge) {
  setNotice(false);
  setVisible(banner.has_value());
  text_->setText(banner ? QString::fromStdString(*banner) : QString());
  acknowledge_->setEnabled(can_acknowledge);
}

}  // namespace busboy
