// The console driving a UR controller over its real protocols: busboy's emulator on free
// loopback ports, the robot station behind the engine, offscreen. A Tier 1 table clears with
// the trips and OpT of the simulated cell; a protective stop pauses the run with the banner and
// the run goes on only after Acknowledge (which sends the unlock); a dropped connection faults
// the run and loses no logged action.
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include "console_fixture.h"
#include "emulator/ursim.h"
#include "robot_station.h"
#include "run_database.h"
#include "run_log.h"

namespace busboy {
namespace {

using test::kWaitMs;
using test::RunEndCount;

struct RobotConsole {
  explicit RobotConsole(const QTemporaryDir& dir) : sim(emulator()) {
    RobotStationOptions station;
    station.connection.ports = sim.ports();
    db = dir.filePath("runs.sqlite").toStdString();
    engine = std::make_unique<RunEngine>(
        EngineOptions{[station] { return std::make_unique<RobotStation>(station); }, db});
    window =
        std::make_unique<MainWindow>(*engine, WindowOptions{dir.filePath("busboy.ini"), false, {}});
    window->show();
  }
  RobotConsole(const RobotConsole&) = delete;
  RobotConsole& operator=(const RobotConsole&) = delete;
  RobotConsole(RobotConsole&&) = delete;
  RobotConsole& operator=(RobotConsole&&) = delete;
  ~RobotConsole() {
    window->close();
    window.reset();
    engine.reset();
  }
  static UrsimOptions emulator() {
    UrsimOptions o;
    o.ports = UrPorts{0, 0, 0, 0, 0};
    o.controller.time_scale = 10.0;  // the arm moves ten times faster than a real one
    return o;
  }
  RunState state() const {
    const std::optional<RunSnapshot> s = engine->snapshot();
    return s ? s->state : RunState::Idle;
  }
  RunMetrics metrics() const {
    const std::optional<RunSnapshot> s = engine->snapshot();
    return s ? s->metrics : RunMetrics{};
  }
  void start(const std::string& policy) {
    window->generateTable(Tier::One, 1);
    window->planPanel()->setChoice(PolicyChoice{policy, 0.0, 60.0, 1, RunMode::Auto, 1.0});
    QVERIFY(window->startRun().ok());
  }

  Ursim sim;
  std::filesystem::path db;
  std::unique_ptr<RunEngine> engine;
  std::unique_ptr<MainWindow> window;
};

}  // namespace

class ConsoleRobotTest : public QObject {
  Q_OBJECT

 private slots:
  void tier1ClearsThroughTheEmulatorAsInTheSimulatedCell() {
    QTemporaryDir dir;
    RunMetrics through;
    {
      RobotConsole c(dir);
      RunEndCount ended(*c.engine);
      c.start("pull");
      // A fault (none is injected) would wait for an operator: say which, rather than wait.
      QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1 || c.state() == RunState::Faulted, 3 * kWaitMs);
      QVERIFY2(ended.count() == 1, qPrintable("the run faulted: " + c.window->banner()->text()));
      through = *c.engine->lastResult();
      QVERIFY(c.window->indicators()->text().contains("running", Qt::CaseInsensitive));
      QVERIFY(c.sim.controller().movesStarted() >
              4 * through.actions);  // every action was moves on the controller
    }
    QVERIFY2(through.cleared, through.fault ? through.fault->c_str() : "not cleared");
    QTemporaryDir other;
    test::Console simulated(other);
    RunEndCount ended(*simulated.engine);
    simulated.window->generateTable(Tier::One, 1);
    simulated.window->planPanel()->setChoice(
        PolicyChoice{"pull", 0.0, 60.0, 1, RunMode::Auto, 1.0});
    QVERIFY(simulated.window->startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    const RunMetrics expected = *simulated.engine->lastResult();
    QCOMPARE(through.trips, expected.trips);
    QCOMPARE(through.binned, expected.binned);
    QCOMPARE(through.opt, expected.opt);
  }

  void aProtectiveStopPausesTheRunUntilAcknowledgeSendsTheUnlock() {
    QTemporaryDir dir;
    RobotConsole c(dir);
    QVERIFY(c.sim.command("busboy protective_stop_move 6 0.2"));
    c.start("pull");
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Faulted, 3 * kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->isVisible(), kWaitMs);
    QVERIFY2(c.window->banner()->text().contains("protective", Qt::CaseInsensitive),
             qPrintable(c.window->banner()->text()));
    QTRY_VERIFY_WITH_TIMEOUT(c.window->indicators()->text().contains("protective stop"), kWaitMs);
    QTest::qWait(1000);  // past the controller's 5 s (simulated): still nothing unlocks by itself
    QVERIFY(c.state() == RunState::Faulted);
    QVERIFY(c.sim.controller().snapshot().safety_mode == UrSafetyMode::ProtectiveStop);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->acknowledgeButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->banner()->acknowledgeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Paused, kWaitMs);
    QVERIFY(c.sim.controller().snapshot().safety_mode ==
            UrSafetyMode::Normal);  // the unlock was sent
    RunEndCount ended(*c.engine);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->pauseButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->pauseButton(), Qt::LeftButton);  // Resume
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 3 * kWaitMs);
    QVERIFY(c.engine->lastResult()->cleared);
  }

  void aDroppedConnectionFaultsTheRunAndLosesNoLoggedAction() {
    QTemporaryDir dir;
    RobotConsole c(dir);
    c.start("pull");
    QTRY_VERIFY_WITH_TIMEOUT(c.metrics().actions >= 2, 3 * kWaitMs);
    c.sim.dropConnections();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Faulted, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->isVisible(), kWaitMs);
    QVERIFY2(c.window->banner()->text().contains("connection lost", Qt::CaseInsensitive),
             qPrintable(c.window->banner()->text()));
    const RunMetrics at_fault = c.metrics();
    {
      const RunDatabase db(c.db);
      const std::vector<LoggedRun> runs = readRuns(db);
      QCOMPARE(runs.size(), std::size_t{1});
      QTRY_COMPARE_WITH_TIMEOUT(readActions(db, runs.front().id).size(), at_fault.records.size(),
                                kWaitMs);
      bool logged = false;
      for (const LoggedEvent& e : readEvents(db, runs.front().id))
        logged = logged || e.text.find("connection lost") != std::string::npos;
      QVERIFY(logged);
    }
    QTRY_VERIFY_WITH_TIMEOUT(c.window->banner()->acknowledgeButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->banner()->acknowledgeButton(), Qt::LeftButton);  // reconnects
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == RunState::Paused, kWaitMs);
    RunEndCount ended(*c.engine);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->planPanel()->pauseButton()->isEnabled(), kWaitMs);
    QTest::mouseClick(c.window->planPanel()->pauseButton(), Qt::LeftButton);  // Resume
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 3 * kWaitMs);
    QVERIFY(c.engine->lastResult()->cleared);
  }
};

}  // namespace busboy

QTEST_MAIN(busboy::ConsoleRobotTest)
#include "test_console_robot.moc"
