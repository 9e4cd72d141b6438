#include "calibration_dock.h"

#include <mutex>
#include <string>
#include <utility>

#include <QFileDialog>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QVBoxLayout>

#include "common/log.h"
#include "frame_image.h"

namespace busboy {
namespace {

// A label that wraps and can be selected (to copy a reason into a report).
QLabel* textLabel(QWidget* parent, const QString& text = {}) {
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

QLabel* heading(QWidget* parent, const QString& text) {
  QLabel* label = textLabel(parent, text);
  QFont font = label->font();
  font.setBold(true);
  label->setFont(font);
  return label;
}

constexpr int kBoardImageWidth = 240;  // px

enum class Verdict { None, Accepted, Refused };

void showVerdict(QLabel* label, const std::string& text, Verdict verdict) {
  label->setText(QString::fromStdString(text));
  const char* colour = verdict == Verdict::Accepted  ? "color: #1b7f2a;"
                       : verdict == Verdict::Refused ? "color: #b3261e;"
                                                     : "";
  label->setStyleSheet(colour);
}

}  // namespace

// The engine thread's answers, read on the GUI thread when the engine says it used the station.
struct CalibrationDock::Mailbox {
  std::mutex mutex;
  std::optional<std::pair<CellFile, CharucoBoardSpec>> setup;
  std::optional<Result<CameraCalibration>> camera;
  QImage board_image;  // made on the engine thread (a QImage may be)
  std::vector<std::pair<std::size_t, Result<Eigen::Vector3d>>> points;
  std::vector<std::string> errors;
  int done = 0;  // tasks ended
};

CalibrationDock::CalibrationDock(RunEngine& engine, QWidget* parent)
    : QWidget(parent), engine_(engine), mailbox_(std::make_shared<Mailbox>()) {
  setObjectName("calibrationPanel");
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  activity_ = textLabel(content);
  layout->addWidget(activity_);

  layout->addWidget(heading(
      content,
      tr("1. Camera: lay the ChArUco board on the cleared table, then take a frame of it.")));
  board_button_ = new QPushButton(tr("Take board frame"), content);
  board_button_->setObjectName("takeBoardFrameButton");
  board_button_->setToolTip(
      tr("One frame of the board through the station's camera; the camera's pose from it"));
  layout->addWidget(board_button_, 0, Qt::AlignLeft);
  board_image_ = new QLabel(content);
  board_image_->setObjectName("boardImage");
  board_image_->setToolTip(tr("The board's frame as the camera saw it"));
  board_image_->hide();
  camera_status_ = textLabel(content);
  camera_status_->setObjectName("cameraStatus");
  camera_pose_ = textLabel(content);
  camera_pose_->setObjectName("cameraPose");
  // The frame beside what was found in it, so that both fit the dock's height.
  auto* camera_row = new QHBoxLayout;
  camera_row->addWidget(board_image_, 0, Qt::AlignTop);
  auto* camera_text = new QVBoxLayout;
  camera_text->addWidget(camera_status_);
  camera_text->addWidget(camera_pose_);
  camera_text->addStretch(1);
  camera_row->addLayout(camera_text, 1);
  layout->addLayout(camera_row);

  layout->addWidget(heading(
      content,
      tr("2. Robot base: touch the tool centre point to each marked point in turn and record it.")));
  points_box_ = new QWidget(content);
  layout->addWidget(points_box_);
  base_status_ = textLabel(content);
  base_status_->setObjectName("baseStatus");
  base_pose_ = textLabel(content);
  base_pose_->setObjectName("basePose");
  layout->addWidget(base_status_);
  layout->addWidget(base_pose_);

  layout->addWidget(
      heading(content, tr("3. Save the accepted results into a cell file (busboy --cell).")));
  save_summary_ = textLabel(content);
  layout->addWidget(save_summary_);
  save_button_ = new QPushButton(tr("Save to cell file..."), content);
  save_button_->setObjectName("saveCellFileButton");
  layout->addWidget(save_button_, 0, Qt::AlignLeft);
  save_status_ = textLabel(content);
  save_status_->setObjectName("saveStatus");
  layout->addWidget(save_status_);
  layout->addStretch(1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);

  connect(board_button_, &QPushButton::clicked, this, [this] { takeBoardFrame(); });
  connect(save_button_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save to cell file"), "cell.json",
                                                      tr("Cell files (*.json)"));
    if (!path.isEmpty()) saveTo(path);
  });
  connect(
      &engine_, &RunEngine::stationUsed, this, [this] { collect(); }, Qt::QueuedConnection);
  // The station is the run's while one goes on: the buttons wait for its end.
  for (auto signal : {&RunEngine::runStarted, &RunEngine::runEnded, &RunEngine::startFailed}) {
    connect(
        &engine_, signal, this,
        [this] {
          if (!calibration_ && !busy() && !engine_.runGoing()) askSetup();  // refused during a run
          showState();
        },
        Qt::QueuedConnection);
  }
  askSetup();
  showState();
}

void CalibrationDock::askSetup() {
  // Which cell and which board: the station is made on the engine thread.
  ask([mailbox = mailbox_](Station& station) {
    auto setup = std::make_pair(station.cellFile(), station.calibrationBoard());
    const std::lock_guard lock(mailbox->mutex);
    mailbox->setup = std::move(setup);
  });
}

CalibrationDock::~CalibrationDock() = default;

void CalibrationDock::ask(std::function<void(Station&)> task) {
  const Result<void> asked =
      engine_.useStation([mailbox = mailbox_, task = std::move(task)](Station& station) {
        try {
          task(station);
        } catch (const std::exception& e) {
          const std::lock_guard lock(mailbox->mutex);
          mailbox->errors.emplace_back(e.what());
        }
        const std::lock_guard lock(mailbox->mutex);
        ++mailbox->done;
      });
  if (!asked) {
    note_ = QString::fromStdString(asked.reason);
    showState();
    return;
  }
  ++pending_;
  showState();
}

void CalibrationDock::takeBoardFrame() {
  if (!calibration_) return;
  ask([mailbox = mailbox_, board = calibration_->board(),
       options = calibration_->cameraOptions()](Station& station) {
    const Result<RgbdFrame> frame = station.boardFrame();
    Result<CameraCalibration> result = calibrateFromFrame(frame, board, options);
    QImage image =
        frame ? colourImage(*frame).scaledToWidth(kBoardImageWidth, Qt::SmoothTransformation)
              : QImage();
    const std::lock_guard lock(mailbox->mutex);
    mailbox->camera = std::move(result);
    mailbox->board_image = std::move(image);
  });
}

void CalibrationDock::recordPoint(int index) {
  if (!calibration_ || index < 0 ||
      static_cast<std::size_t>(index) >= calibration_->points().size())
    return;
  const auto i = static_cast<std::size_t>(index);
  ask([mailbox = mailbox_, i, point = calibration_->points()[i].in_table](Station& station) {
    Result<Eigen::Vector3d> tcp = station.touchPoint(point);
    const std::lock_guard lock(mailbox->mutex);
    mailbox->points.emplace_back(i, std::move(tcp));
  });
}

bool CalibrationDock::saveTo(const QString& path) {
  if (!calibration_) return false;
  const Result<void> saved = calibration_->save(path.toStdString());
  const std::string text = saved
                               ? "Saved to " + path.toStdString() + "; start busboy with --cell " +
                                     path.toStdString() + " to run on it"
                               : "Not saved: " + saved.reason;
  showVerdict(save_status_, text, saved ? Verdict::Accepted : Verdict::Refused);
  log(saved ? LogLevel::Info : LogLevel::Error, "calibration: " + text);
  return saved.ok();
}

void CalibrationDock::collect() {
  Mailbox taken;
  {
    const std::lock_guard lock(mailbox_->mutex);
    taken.setup = std::exchange(mailbox_->setup, std::nullopt);
    taken.camera = std::exchange(mailbox_->camera, std::nullopt);
    taken.board_image = std::exchange(mailbox_->board_image, QImage());
    taken.points = std::exchange(mailbox_->points, {});
    taken.errors = std::exchange(mailbox_->errors, {});
    taken.done = std::exchange(mailbox_->done, 0);
  }
  if (taken.done == 0) return;  // another user of the station
  pending_ = std::max(0, pending_ - taken.done);
  if (taken.setup) {
    calibration_.emplace(std::move(taken.setup->first), std::move(taken.setup->second));
    buildPointRows();
  }
  if (calibration_) {
    if (taken.camera) {
      calibration_->setCameraResult(std::move(*taken.camera));
      board_image_->setPixmap(QPixmap::fromImage(taken.board_image));
      board_image_->setVisible(!taken.board_image.isNull());
    }
    for (auto& [i, tcp] : taken.points) calibration_->recordPoint(i, std::move(tcp));
  }
  note_ = taken.errors.empty()
              ? QString()
              : QString::fromStdString("The station failed: " + taken.errors.back());
  showState();
  emit updated();
}

void CalibrationDock::buildPointRows() {
  auto* grid = new QGridLayout(points_box_);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setColumnStretch(1, 1);
  for (std::size_t i = 0; i < calibration_->points().size(); ++i) {
    auto* button = new QPushButton(tr("Record point %1").arg(i + 1), points_box_);
    button->setObjectName(QString("recordPointButton%1").arg(i + 1));
    button->setToolTip(
        tr("The TCP rests on this point: read its position in the robot's base frame"));
    QLabel* label = textLabel(points_box_);
    QLabel* status = textLabel(points_box_);
    grid->addWidget(button, static_cast<int>(2 * i), 0, Qt::AlignTop);
    grid->addWidget(label, static_cast<int>(2 * i), 1);
    grid->addWidget(status, static_cast<int>(2 * i + 1), 1);
    connect(button, &QPushButton::clicked, this, [this, i] { recordPoint(static_cast<int>(i)); });
    point_buttons_.push_back(button);
    point_labels_.push_back(label);
    point_status_.push_back(status);
  }
}

void CalibrationDock::showState() {
  const bool running = engine_.runGoing();
  // Not disabled while the station works on a step: a disabled button with the focus would hand
  // it on and scroll the dock under the operator's pointer. A click meanwhile queues its step.
  const bool ready = calibration_.has_value() && !running;
  board_button_->setEnabled(ready);
  for (QPushButton* b : point_buttons_) b->setEnabled(ready);
  if (busy()) {
    activity_->setText(calibration_ ? tr("The station is working...")
                                    : tr("Asking the station for its cell..."));
  } else if (running) {
    activity_->setText(tr("A run is going on: calibrate between runs."));
  } else {
    // Always a line, so that the buttons below do not jump as it comes and goes.
    activity_->setText(note_.isEmpty() ? tr("Ready.") : note_);
  }
  if (!calibration_) {
    save_button_->setEnabled(false);
    return;
  }
  const CellCalibration& c = *calibration_;
  const Verdict camera = !c.camera()          ? Verdict::None
                         : c.cameraAccepted() ? Verdict::Accepted
                                              : Verdict::Refused;
  showVerdict(camera_status_, "Camera: " + c.cameraStatus(), camera);
  camera_pose_->setText(QString::fromStdString(c.cameraPose()));
  camera_pose_->setVisible(c.cameraAccepted());
  const std::vector<PointRow> rows = c.pointRows();
  for (std::size_t i = 0; i < rows.size() && i < point_labels_.size(); ++i) {
    point_labels_[i]->setText(QString::fromStdString(rows[i].label));
    showVerdict(point_status_[i], rows[i].status,
                rows[i].refused ? Verdict::Refused : Verdict::None);
  }
  const Verdict base = !c.fit()           ? Verdict::None
                       : c.baseAccepted() ? Verdict::Accepted
                                          : Verdict::Refused;
  showVerdict(base_status_, "Base: " + c.baseStatus(), base);
  base_pose_->setText(QString::fromStdString(c.basePose()));
  base_pose_->setVisible(c.baseAccepted());
  save_summary_->setText(QString::fromStdString(c.saveSummary()));
  save_button_->setEnabled(c.canSave());
}

}  // namespace busboy
