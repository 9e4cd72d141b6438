// The Calibration dock in the console's window, offscreen (QtTest): on the simulated cell the
// board's frame calibrates the camera to the twin's true pose and the four touched points the
// base to its true pose, and the results are saved into a cell file; a frame without the board
// is refused with the reason.
#include <cmath>
#include <cstdio>

#include <QDockWidget>
#include <QMenuBar>

#include "console_fixture.h"
#include "kinematics/robot_model.h"

namespace busboy::test {

namespace {

double millimetresBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return 1000.0 * (a.translation() - b.translation()).norm();
}

double degreesBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

// The simulated cell, but its "board frame" is a look at the empty table: the board was not laid.
class BoardlessStation final : public Station {
 public:
  BoardlessStation() : inner_(SimulatedStationOptions{}) {}
  std::string name() const override { return inner_.name() + ", no board"; }
  bool simulated() const override { return true; }
  const PlanningModel& model() const override { return inner_.model(); }
  std::unique_ptr<RunSession> open(const RunRequest& request) override {
    return inner_.open(request);
  }
  std::optional<Sighting> look(const TableState& scene) override { return inner_.look(scene); }
  std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const override {
    return inner_.timeModel(bin_delay_s);
  }
  CharucoBoardSpec calibrationBoard() const override { return inner_.calibrationBoard(); }
  Result<RgbdFrame> boardFrame() override {
    const std::optional<Sighting> seen = inner_.look(TableState(model().cell.table));
    if (!seen || !seen->frame) return Result<RgbdFrame>::refused("no look");
    return Result<RgbdFrame>::success(*seen->frame);
  }

 private:
  SimulatedStation inner_;
};

}  // namespace

class CalibrationDockTest : public QObject {
  Q_OBJECT

 private slots:
  void theSimulatedCellCalibratesFromItsOwnFrames() {
    QTemporaryDir dir;
    Console c(dir);
    auto* dock_widget = c.window->findChild<QDockWidget*>("calibrationDock");
    QVERIFY(dock_widget != nullptr);
    bool in_view_menu = false;
    for (QAction* menu : c.window->menuBar()->actions()) {
      if (menu->menu() && menu->menu()->actions().contains(dock_widget->toggleViewAction()))
        in_view_menu = true;
    }
    QVERIFY(in_view_menu);
    CalibrationDock* dock = c.window->calibrationDock();
    QTRY_VERIFY_WITH_TIMEOUT(dock->calibration() != nullptr && !dock->busy(), kWaitMs);
    QVERIFY(dock->boardButton()->isEnabled());
    QVERIFY(!dock->saveButton()->isEnabled());

    // Step 1: the board's frame, through the button.
    QTest::mouseClick(dock->boardButton(), Qt::LeftButton);
    QVERIFY(dock->busy());
    QTRY_VERIFY_WITH_TIMEOUT(!dock->busy(), kWaitMs);
    const CellCalibration& calibration = *dock->calibration();
    QVERIFY2(calibration.cameraAccepted(), qPrintable(dock->cameraStatusText()));
    QVERIFY2(dock->cameraStatusText().startsWith("Camera: Accepted: RMS "),
             qPrintable(dock->cameraStatusText()));
    QVERIFY2(dock->cameraStatusText().contains("48 of 48 corners"),
             qPrintable(dock->cameraStatusText()));
    QVERIFY2(dock->cameraPoseText().startsWith("Camera at ("), qPrintable(dock->cameraPoseText()));
    QVERIFY2(dock->cameraPoseText().contains("from the cell's"),
             qPrintable(dock->cameraPoseText()));
    QVERIFY(dock->showsBoardImage());
    const Eigen::Isometry3d camera = (**calibration.camera()).camera_to_table;
    const double camera_mm = millimetresBetween(camera, overheadCameraPose());
    const double camera_deg = degreesBetween(camera, overheadCameraPose());
    std::printf("camera: %.3f mm, %.4f deg from the twin's true pose; %s\n", camera_mm, camera_deg,
                qPrintable(dock->cameraStatusText()));
    QVERIFY2(camera_mm < 1.0, qPrintable(QString::number(camera_mm)));
    QVERIFY2(camera_deg < 0.1, qPrintable(QString::number(camera_deg)));
    QVERIFY(dock->saveButton()->isEnabled());

    // Step 2: the four marked points, the first through its button.
    QCOMPARE(static_cast<int>(calibration.points().size()), 4);
    for (int i = 0; i < 4; ++i) {
      if (i == 0) {
        QTest::mouseClick(dock->pointButton(0), Qt::LeftButton);
      } else {
        dock->recordPoint(i);
      }
      QTRY_VERIFY_WITH_TIMEOUT(!dock->busy(), kWaitMs);
      QVERIFY2(dock->pointStatusText(i).startsWith("TCP ("), qPrintable(dock->pointStatusText(i)));
      if (i < 2)
        QVERIFY2(dock->baseStatusText().startsWith("Base: Record at least 3"),
                 qPrintable(dock->baseStatusText()));
    }
    QVERIFY2(calibration.baseAccepted(), qPrintable(dock->baseStatusText()));
    QVERIFY2(dock->baseStatusText().contains("over 4 points"), qPrintable(dock->baseStatusText()));
    for (int i = 0; i < 4; ++i)
      QVERIFY2(dock->pointStatusText(i).contains("residual"), qPrintable(dock->pointStatusText(i)));
    const Eigen::Isometry3d base = (**calibration.fit()).base_to_table;
    const double base_mm = millimetresBetween(base, defaultCellRobot().baseInTable());
    std::printf("base: %.4f mm, %.5f deg from the true base; %s\n", base_mm,
                degreesBetween(base, defaultCellRobot().baseInTable()),
                qPrintable(dock->baseStatusText()));
    QVERIFY2(base_mm < 1.0, qPrintable(QString::number(base_mm)));

    // Step 3: saved into a cell file.
    const QString path = dir.filePath("calibrated-cell.json");
    QVERIFY2(dock->saveTo(path), qPrintable(dock->saveStatusText()));
    QVERIFY(dock->saveStatusText().startsWith("Saved to "));
    const CellFile saved = readCellFile(path.toStdString());
    QVERIFY(millimetresBetween(saved.camera_to_table, camera) < 1e-6);
    QVERIFY(millimetresBetween(saved.base_in_table, base) < 1e-6);
    QVERIFY(saved.camera_reprojection_error_px.has_value());
    QVERIFY(saved.base_fit_residual_m.has_value());
  }

  void theStepsWaitWhileARunGoesOn() {
    QTemporaryDir dir;
    Console c(dir);
    CalibrationDock* dock = c.window->calibrationDock();
    QTRY_VERIFY_WITH_TIMEOUT(dock->calibration() != nullptr && !dock->busy(), kWaitMs);
    c.window->generateTable(Tier::Cups0, 2);
    QVERIFY(c.window->startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(
        !dock->boardButton()->isEnabled() && !dock->pointButton(0)->isEnabled(), kWaitMs);
    QVERIFY2(dock->activityText().contains("A run is going on"), qPrintable(dock->activityText()));
    // Asked anyway (no button): refused by the engine, the station untouched.
    QVERIFY(c.engine->useStation([](Station&) {}).reason.find("a run is going on") !=
            std::string::npos);
    QVERIFY(c.window->control(RunControl::Abort).ok());
    QTRY_VERIFY_WITH_TIMEOUT(dock->boardButton()->isEnabled(), kWaitMs);
    QCOMPARE(dock->activityText(), QString("Ready."));
  }

  void aFrameWithoutTheBoardIsRefusedWithTheReason() {
    QTemporaryDir dir;
    RunEngine engine(EngineOptions{[] { return std::make_unique<BoardlessStation>(); }, {}});
    MainWindow window(engine, WindowOptions{dir.filePath("busboy.ini"), false, {}});
    window.show();
    CalibrationDock* dock = window.calibrationDock();
    QTRY_VERIFY_WITH_TIMEOUT(dock->calibration() != nullptr && !dock->busy(), kWaitMs);
    dock->takeBoardFrame();
    QTRY_VERIFY_WITH_TIMEOUT(!dock->busy(), kWaitMs);
    QVERIFY(!dock->calibration()->cameraAccepted());
    QVERIFY2(dock->cameraStatusText().startsWith("Camera: Refused: "),
             qPrintable(dock->cameraStatusText()));
    QVERIFY2(dock->cameraStatusText().contains("the board is not seen"),
             qPrintable(dock->cameraStatusText()));
    QVERIFY(dock->cameraPoseText().isEmpty());
    QVERIFY(!dock->saveButton()->isEnabled());
    QVERIFY2(!dock->saveTo(dir.filePath("cell.json")), qPrintable(dock->saveStatusText()));
    QVERIFY2(dock->saveStatusText().contains("nothing to save"),
             qPrintable(dock->saveStatusText()));
    window.close();
  }
};

}  // namespace busboy::test

QTEST_MAIN(busboy::test::CalibrationDockTest)
#include "test_calibration_dock.moc"
