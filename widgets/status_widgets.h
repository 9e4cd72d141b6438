// The status bar's device indicators and the fault banner. Both only show what they are given:
// the device report (console/device_report.h) and the presentation's banner.
#pragma once

#include <optional>
#include <string>

#include <QFrame>
#include <QLabel>
#include <QPushButton>
#include <QStatusBar>

#include "device_report.h"

namespace busboy {

class DeviceIndicators : public QObject {
  Q_OBJECT

 public:
  explicit DeviceIndicators(QStatusBar* bar);
  void apply(const DeviceReport& report);
  QString text() const;  // every indicator's text, " | " between

 private:
  QLabel* arm_;
  QLabel* gripper_;
  QLabel* camera_;
  QLabel* robot_;
  QLabel* safety_;
};

// A red band across the window: what stopped the run and what to do, with Acknowledge. It stays
// while the presentation has a banner, that is until the operator acknowledges.
class FaultBanner : public QFrame {
  Q_OBJECT

 public:
  explicit FaultBanner(QWidget* parent = nullptr);
  void apply(const std::optional<std::string>& banner, bool can_acknowledge);
  // A notice, not a fault (a replay is on show): blue, with no Acknowledge.
  void notice(const std::string& text);
  bool isNotice() const { return notice_; }
  QString text() const { return text_->text(); }
  QPushButton* acknowledgeButton() const { return acknowledge_; }

 signals:
  void acknowledged();

 private:
  void setNotice(bool notice);

  QLabel* text_;
  QPushButton* acknowledge_;
  bool notice_ = true;  // so the first setNotice(false) styles it
};

}  // namespace busboy
