// The Calibration dock: the walk-through of console/cell_calibration.h. Step 1 takes a frame of
// the board through the station's camera and shows the camera's pose, RMS and corners, accepted
// or refused with the reason; step 2 records the TCP at each marked point and shows the fit's
// residuals; step 3 saves the accepted results into a cell file. Thin: the texts come from
// CellCalibration, the frames and touches are the station's, done on the engine thread
// (RunEngine::useStation), and the calibration itself is worked out there too.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QWidget>

#include "cell_calibration.h"
#include "run_engine.h"

namespace busboy {

class CalibrationDock : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationDock(RunEngine& engine, QWidget* parent = nullptr);
  Q_DISABLE_COPY_MOVE(CalibrationDock)
  ~CalibrationDock() override;

  // What the buttons do; each asks the engine and returns at once (a step asked while another is
  // worked on waits its turn), updated() follows the answer.
  void takeBoardFrame();
  void recordPoint(int index);
  // Saves to `path` (the "Save to cell file..." dialog's choice); false with the reason shown.
  bool saveTo(const QString& path);

  // Null until the station said which cell and board it has.
  const CellCalibration* calibration() const { return calibration_ ? &*calibration_ : nullptr; }
  bool busy() const { return pending_ > 0; }
  QPushButton* boardButton() const { return board_button_; }
  QPushButton* pointButton(int index) const {
    return point_buttons_.at(static_cast<std::size_t>(index));
  }
  QPushButton* saveButton() const { return save_button_; }
  bool showsBoardImage() const {
    return board_image_->isVisibleTo(this) && !board_image_->pixmap(Qt::ReturnByValue).isNull();
  }
  QString activityText() const { return activity_->text(); }
  QString cameraStatusText() const { return camera_status_->text(); }
  QString cameraPoseText() const { return camera_pose_->text(); }
  QString baseStatusText() const { return base_status_->text(); }
  QString pointStatusText(int index) const {
    return point_status_.at(static_cast<std::size_t>(index))->text();
  }
  QString saveStatusText() const { return save_status_->text(); }

 signals:
  void updated();  // the dock shows an answer of the station

 private:
  struct Mailbox;
  void ask(std::function<void(Station&)> task);
  void askSetup();
  void collect();
  void buildPointRows();
  void showState();

  RunEngine& engine_;
  std::shared_ptr<Mailbox> mailbox_;  // the engine thread's answers, shared with its tasks
  std::optional<CellCalibration> calibration_;
  int pending_ = 0;
  QString note_;  // the last refusal or failure of the station, "" when none
  QLabel* activity_;
  QPushButton* board_button_;
  QLabel* board_image_;  // the board's frame as the camera saw it, small
  QLabel* camera_status_;
  QLabel* camera_pose_;
  QWidget* points_box_;
  std::vector<QLabel*> point_labels_;
  std::vector<QPushButton*> point_buttons_;
  std::vector<QLabel*> point_status_;
  QLabel* base_status_;
  QLabel* base_pose_;
  QLabel* save_summary_;
  QPushButton* save_button_;
  QLabel* save_status_;
};

}  // namespace busboy
