// The console's window, driven as an operator drives it, with no display: Step, Approve and
// Skip, Pause and Resume mid-action, Abort, an Auto run against busboy-eval, a protective stop,
// the layout across a restart, what the camera and twin views show, and the executable's
// screenshot.
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>

#include "console_fixture.h"
#include "kinematics/urdf_robot.h"
#include "log_panel.h"
#include "model/scene_file.h"
#include "recording/recording.h"
#include "run_log.h"
#include "sim/evaluation.h"
#include "sim/simulated_cell.h"
#include "sim/time_model_cost.h"
#include "twin_cells.h"

namespace busboy::test {

class ConsoleWindowTest : public QObject {
  Q_OBJECT

 private:
  static void startRun(Console& c, RunMode mode, const std::string& policy = "consolidate") {
    c.window->generateTable(Tier::One, 3);
    c.window->planPanel()->setChoice(PolicyChoice{policy, 0.0, 60.0, 3, mode, 1.0});
    QVERIFY(c.window->startRun().ok());
  }
  // A key works once the window shows its action enabled, as an operator would see it.
  static void press(Console& c, const char* action, Qt::Key key,
                    Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QTRY_VERIFY_WITH_TIMEOUT(c.window->action(action)->isEnabled(), kWaitMs);
    QTest::keyClick(c.window.get(), key, modifiers);
  }
  static void abortAndWait(Console& c) {
    RunEndCount ended(*c.engine);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->abortButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->abortButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
  }

 private slots:
  void stepThreeActions() {
    QTemporaryDir dir;
    Console c(dir);
    startRun(c, RunMode::Step);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->nextButton()->isEnabled(), kWaitMs);
    QVERIFY(!c.window->planPanel()->approveButton()->isEnabled());
    QVERIFY(!c.window->planPanel()->offeredText().isEmpty());
    // Next by the button, by Space and by the Run menu's action.
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->nextButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->nextButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(1), kWaitMs);
    press(c, "goAction", Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(2), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->action("goAction")->isEnabled(), kWaitMs);
    c.window->action("goAction")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(3), kWaitMs);
    c.window->refresh();
    QCOMPARE(c.window->runPanel()->figure("actions"), QString("3"));
    QCOMPARE(c.window->runPanel()->timeline()->rowCount(), 3);
    QVERIFY(c.window->runPanel()->figure("binned").toInt() > 0);
    const std::int64_t id = c.engine->lastRunId();
    abortAndWait(c);
    const RunLog log(c.db);
    const std::vector<LoggedAction> rows = log.actions(id);
    QCOMPARE(rows.size(), std::size_t{3});
    for (const LoggedAction& a : rows)
      QCOMPARE(QString::fromStdString(a.decided_by), QString("stepped"));
    QCOMPARE(QString::fromStdString(log.runs().front().status), QString("aborted"));
    QCOMPARE(log.runs().front().actions, 3);
  }

  void approveWithOneSkip() {
    QTemporaryDir dir;
    Console c(dir);
    startRun(c, RunMode::Approve);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->approveButton()->isEnabled(), kWaitMs);
    QVERIFY(!c.window->planPanel()->nextButton()->isEnabled());
    const Action skipped = c.engine->snapshot()->offered->action;
    press(c, "skipAction", Qt::Key_S);
    // Another action is on offer, the skipped one counted.
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0) && !(c.engine->snapshot()->offered->action == skipped),
                             kWaitMs);
    QCOMPARE(c.engine->snapshot()->metrics.skipped.size(), std::size_t{1});
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->approveButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->approveButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(1), kWaitMs);
    const RunMetrics m = c.engine->snapshot()->metrics;
    QVERIFY(!(m.records.front().decision.action == skipped));  // the skipped one was not executed
    QVERIFY(m.records.front().how == DecidedBy::Approved);
    const std::int64_t id = c.engine->lastRunId();
    abortAndWait(c);
    const std::vector<LoggedAction> rows = RunLog(c.db).actions(id);
    QCOMPARE(rows.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(rows[0].decided_by), QString("skipped"));
    QCOMPARE(QString::fromStdString(rows[0].outcome), QString("skipped"));
    QCOMPARE(QString::fromStdString(rows[1].decided_by), QString("approved"));
  }

  void pauseMidActionThenResume() {
    QTemporaryDir dir;
    Console c(dir, 0.5);  // paced, so that an action lasts long enough to pause in
    startRun(c, RunMode::Step);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->nextButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->nextButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Executing && c.engine->snapshot()->step,
                             kWaitMs);
    press(c, "pauseAction", Qt::Key_P);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Paused, kWaitMs);
    c.window->refresh();
    QCOMPARE(c.window->planPanel()->pauseButton()->text(), QString("Resume"));
    QTRY_VERIFY_WITH_TIMEOUT(
        c.engine->devices().arm_state && !c.engine->devices().arm_state->moving, kWaitMs);
    QTest::qWait(300);
    QVERIFY(c.state() == RunState::Paused);  // it holds until resumed
    QCOMPARE(c.actions(), 0);                // the first action has not ended
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->pauseButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->pauseButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(1), kWaitMs);
    QVERIFY(c.engine->snapshot()->metrics.records.front().execution.status ==
            ExecutionStatus::Succeeded);
    abortAndWait(c);
  }

  void abortIsLogged() {
    QTemporaryDir dir;
    Console c(dir);
    startRun(c, RunMode::Step);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    press(c, "abortAction", Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Aborted, kWaitMs);
    c.engine->waitIdle();
    const std::vector<LoggedRun> runs = RunLog(c.db).runs();
    QCOMPARE(runs.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(runs.front().status), QString("aborted"));
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->startButton()->isEnabled(), kWaitMs);
  }

  void autoRunEqualsBusboyEval() {
    QTemporaryDir dir;
    Console c(dir);
    RunEndCount ended(*c.engine);
    startRun(c, RunMode::Auto);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    const RunMetrics console = *c.engine->lastResult();
    QVERIFY(console.cleared);

    // busboy-eval --tiers 1 --scenes 1 --seed 3 --policies consolidate --devices twin --perception
    // on
    const PlanningModel& model = defaultPlanningModel();
    auto motion = std::make_shared<const CellMotion>(loadCellRobot().model, model.cell);
    const KinematicTimeModel time(motion, KinematicTimeModel::Parameters{});
    EvaluationSettings settings;
    settings.policies = {"consolidate"};
    settings.optimum = false;
    const TimeModelCost cost(time, model, settings.noise, 60.0);
    settings.cost = &cost;
    const std::vector<EvaluationRow> rows =
        evaluate({generateTierScenes(Tier::One, 1, 3)}, settings, model,
                 perceivingTwinCells(motion, KinematicTimeModel::Parameters{}));
    QCOMPARE(rows.size(), std::size_t{1});
    QCOMPARE(console.time_s, rows[0].time_s);
    QCOMPARE(static_cast<double>(console.trips), rows[0].trips);
    QCOMPARE(console.opt, rows[0].opt);
    QCOMPARE(console.failures, rows[0].failures);
    const std::vector<LoggedRun> runs = RunLog(c.db).runs();
    QCOMPARE(QString::fromStdString(runs.front().status), QString("done"));
    QCOMPARE(runs.front().opt, console.opt);
  }

  void protectiveStopRaisesTheBannerUntilAcknowledged() {
    QTemporaryDir dir;
    Console c(dir);
    startRun(c, RunMode::Step);
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    auto* cell = dynamic_cast<SimulatedCell*>(c.engine->cellForTesting());
    QVERIFY(cell != nullptr);
    cell->simulatedArm()->injectFault(DeviceStatus::ProtectiveStop, 0.5);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->nextButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->nextButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Faulted, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->isVisible(), kWaitMs);
    QVERIFY2(c.window->banner()->text().contains("protective", Qt::CaseInsensitive),
             qPrintable(c.window->banner()->text()));
    QTRY_VERIFY_WITH_TIMEOUT(c.window->indicators()->text().contains("protective stop"), kWaitMs);
    QTest::qWait(300);
    QVERIFY(c.state() == RunState::Faulted);  // nothing goes on, nothing unlocks by itself
    QVERIFY(c.window->banner()->isVisible());
    QVERIFY(!c.window->planPanel()->nextButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->acknowledgeButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->banner()->acknowledgeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Paused, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(!c.window->banner()->isVisible(), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->pauseButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->pauseButton(), Qt::LeftButton);  // Resume
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(1), kWaitMs);
    abortAndWait(c);
  }

  void layoutSurvivesARestart() {
    QTemporaryDir dir;
    {
      Console c(dir);
      QTest::qWait(50);  // the window has laid itself out
      c.window->findChild<QDockWidget*>("logDock")->hide();
      c.window->resize(1300, 900);
    }
    {
      Console c(dir);
      QVERIFY(c.window->findChild<QDockWidget*>("logDock")->isHidden());
      QCOMPARE(c.window->size(), QSize(1300, 900));
      c.window->resetLayout();
      QVERIFY(!c.window->findChild<QDockWidget*>("logDock")->isHidden());
      c.window->findChild<QDockWidget*>("logDock")->hide();
    }
    Console c(dir, 0.0, /*reset_layout=*/true);
    QTest::qWait(50);
    QVERIFY(!c.window->findChild<QDockWidget*>("logDock")->isHidden());
  }

  void cameraViewShowsTheFrameAndHoverNamesItems() {
    QTemporaryDir dir;
    Console c(dir);
    c.window->generateTable(Tier::One, 3);
    CameraCanvas* canvas = c.window->cameraView()->canvas();
    QTRY_VERIFY_WITH_TIMEOUT(!canvas->image().isNull() && !canvas->overlay().items.empty(),
                             kWaitMs);
    QCOMPARE(canvas->overlay().items.size(), std::size_t{12});
    // The frame's pixels are in the widget: with the overlays cleared for the grab, it shows the
    // image (the outlines and labels, and the action on offer once the plan is in, cover a share
    // of any sample grid that depends on how far the run has got).
    const CameraOverlay shown = canvas->overlay();
    canvas->setOverlay({});
    const QImage grab = canvas->grab().toImage();
    canvas->setOverlay(shown);
    const QImage image = canvas->image();
    int matched = 0;
    int sampled = 0;
    for (int v = 40; v < image.height(); v += 97) {
      for (int u = 40; u < image.width(); u += 89) {
        const QPointF w = canvas->toWidget(Eigen::Vector2d(u, v));
        const QPoint at(static_cast<int>(w.x() * grab.devicePixelRatio()),
                        static_cast<int>(w.y() * grab.devicePixelRatio()));
        if (!grab.rect().contains(at)) continue;
        ++sampled;
        const QColor a = grab.pixelColor(at);
        const QColor b = image.pixelColor(u, v);
        matched += std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
                               std::abs(a.blue() - b.blue()) <
                           40
                       ? 1
                       : 0;
      }
    }
    QVERIFY(sampled > 50);
    QVERIFY2(matched > sampled * 8 / 10,
             qPrintable(QString("%1 of %2 pixels match").arg(matched).arg(sampled)));
    const OverlayItem& item = canvas->overlay().items.front();
    const QString hover = canvas->hoverText(canvas->toWidget(item.pixel));
    QVERIFY2(hover.startsWith(QString::fromStdString(item.id) + " (" +
                              QString::fromStdString(item.kind) + ") at ("),
             qPrintable(hover));
    c.window->cameraView()->setShowDepth(true);
    QVERIFY(canvas->image().pixelColor(image.width() / 2, image.height() / 2) !=
            image.pixelColor(image.width() / 2, image.height() / 2));
  }

  void twinViewIsNotBlankAndFollowsTheArm() {
    QTemporaryDir dir;
    Console c(dir);
    c.window->generateTable(Tier::One, 3);
    TwinView* twin = c.window->twinView();
    QTRY_VERIFY_WITH_TIMEOUT(twin->framesDrawn() > 0 && !twin->canvas()->image().isNull(), kWaitMs);
    const QImage shot = twin->canvas()->grab().toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < shot.height(); y += 3) {
      for (int x = 0; x < shot.width(); x += 3) colours.insert(shot.pixel(x, y));
    }
    QVERIFY2(colours.size() > 200, qPrintable(QString("%1 colours").arg(colours.size())));
    // A run's arm moves and the twin draws it.
    const QImage before = twin->canvas()->image();
    startRun(c, RunMode::Auto);
    QTRY_VERIFY_WITH_TIMEOUT(twin->canvas()->image() != before, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Done, kWaitMs);
  }

  void aRecordedRunPlaysBackToTheSameClearing() {
    QTemporaryDir dir;
    const std::filesystem::path recordings = dir.filePath("recordings").toStdString();
    RunMetrics recorded;
    {
      SimulatedStationOptions station;
      station.pace = 0.0;
      station.record_dir = recordings;
      Console c(dir, station);
      RunEndCount ended(*c.engine);
      startRun(c, RunMode::Auto);
      QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
      recorded = *c.engine->lastResult();
      QVERIFY(recorded.cleared);
    }
    std::vector<std::filesystem::path> runs;
    for (const auto& entry : std::filesystem::directory_iterator(recordings))
      runs.push_back(entry.path());
    QCOMPARE(runs.size(), std::size_t{1});
    const RecordingIndex index = readRecording(runs.front());
    QVERIFY2(index.frames.size() > static_cast<std::size_t>(recorded.actions),
             "a frame for every decision");

    // The same table, policy and seed, seen through the recording instead of the twin's camera.
    QTemporaryDir again;
    SimulatedStationOptions station;
    station.pace = 0.0;
    station.playback = runs.front();
    Console c(again, station);
    RunEndCount ended(*c.engine);
    startRun(c, RunMode::Auto);
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    const RunMetrics played = *c.engine->lastResult();
    QVERIFY(played.cleared);
    QCOMPARE(played.actions, recorded.actions);
    QCOMPARE(played.trips, recorded.trips);
    QCOMPARE(played.opt, recorded.opt);
  }

  // Bad input gets its message and changes nothing: a scene with a cup off the table is
  // refused, naming the item, and the table in front of the cell stays as it was.
  void aSceneWithAnItemOffTheTableIsRefusedAndTheTableStays() {
    QTemporaryDir dir;
    test::Console c(dir);
    c.window->generateTable(Tier::One, 1);
    const TableChoice before = c.window->table();
    nlohmann::json doc = sceneToJson(before.scene);
    doc["items"][0]["x"] = 2.0;
    const QString path = dir.filePath("off-the-table.json");
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(QByteArray::fromStdString(doc.dump(2)));
    }
    QVERIFY(!c.window->openScene(path));
    const QString said = c.window->statusBar()->currentMessage();
    QVERIFY2(said.contains("outside the table") && said.contains("items[0]"), qPrintable(said));
    QVERIFY(c.window->table().scene == before.scene);
    QCOMPARE(c.window->table().label, before.label);
    QCOMPARE(c.window->table().seed, before.seed);
  }

  // The Log dock over a long shift: rows are the book's bounded entries, filtered, with no widget
  // item per cell; the oldest go first and the filter and copy still see the right ones.
  void logPanelKeepsTheNewestEntriesAndFilters() {
    LogPanel panel;
    std::vector<LogEntry> entries;
    entries.reserve(25000);
    for (int i = 0; i < 25000; ++i) {
      entries.push_back(LogEntry{"12:00:00.000", i % 100 == 0 ? LogLevel::Warning : LogLevel::Info,
                                 "message " + std::to_string(i)});
    }
    panel.add(std::move(entries));
    QCOMPARE(panel.book().size(), std::size_t{20000});
    QCOMPARE(panel.book().dropped(), std::size_t{5000});
    QCOMPARE(panel.table()->model()->rowCount(), 20000);
    QCOMPARE(panel.table()->model()->index(0, 2).data().toString(), QString("message 5000"));
    panel.setMinimumLevel(LogLevel::Warning);
    QCOMPARE(panel.table()->model()->rowCount(), 200);
    panel.setSearch("message 249");
    QCOMPARE(panel.table()->model()->rowCount(), 1);
    QVERIFY(panel.copyText().contains("WARNING  message 24900"));
    QCOMPARE(panel.table()->model()->index(0, 1).data().toString(), QString("warning"));
    QVERIFY(panel.table()->model()->index(0, 1).data(Qt::ForegroundRole).value<QColor>().isValid());
  }

  void executableWritesItsScreenshotAndMetrics() {
    QTemporaryDir dir;
    QProcess busboy;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    env.insert("XDG_CONFIG_HOME", dir.filePath("config"));
    busboy.setProcessEnvironment(env);
    const QString shot = dir.filePath("shot.png");
    busboy.start(BUSBOY_CONSOLE_EXE,
                 {"--offscreen", "--policy", "stack", "--tier", "0-cups", "--seed", "2", "--mode",
                  "auto", "--pace", "0", "--run", "--quit-when-done", "--screenshot", shot, "--db",
                  dir.filePath("r.sqlite")});
    QVERIFY(busboy.waitForFinished(kWaitMs));
    const QString out = busboy.readAllStandardOutput();
    QCOMPARE(busboy.exitCode(), 0);
    QVERIFY2(out.contains("busboy: run done: stack on Tier 0-cups, seed 2") && out.contains("OpT"),
             qPrintable(out));
    const QImage image(shot);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= 800);
    // With no display and no --offscreen it says so in one line.
    QProcess bare;
    bare.setProcessEnvironment(env);
    bare.start(BUSBOY_CONSOLE_EXE, QStringList{});
    QVERIFY(bare.waitForFinished(kWaitMs));
    QCOMPARE(bare.exitCode(), 2);
    QVERIFY(QString(bare.readAllStandardError()).contains("--offscreen"));
  }
};

}  // namespace busboy::test

QTEST_MAIN(busboy::test::ConsoleWindowTest)
#include "test_console_window.moc"
