// The replay of a logged run and the history around it, in the console with no display: the Camera
// dock shows the frame each decision was stored with, the Plan dock the decision, back and forward
// and the timeline move through it, the detector re-runs on the frame, nothing reaches the station
// or its devices while it is on show; a live run and busboy-eval's batch runs in one History dock
// with its charts, compare, replay and both reports.

#include <QProcess>
#include <QSignalSpy>

#include "../support/text_file.h"
#include "console_fixture.h"
#include "frame_store.h"
#include "perception/rgbd_frame.h"
#include "run_log.h"

namespace busboy::test {
namespace {

// The simulated station, counting every call that could reach the cell.
class CountingStation final : public Station {
 public:
  explicit CountingStation(std::atomic<int>& calls) : calls_(calls) {
    SimulatedStationOptions options;
    options.pace = 0.0;
    inner_ = std::make_unique<SimulatedStation>(options);
  }
  std::string name() const override { return inner_->name(); }
  bool simulated() const override { return inner_->simulated(); }
  const PlanningModel& model() const override { return inner_->model(); }
  std::unique_ptr<RunSession> open(const RunRequest& request) override {
    ++calls_;
    return inner_->open(request);
  }
  std::optional<Sighting> look(const TableState& scene) override {
    ++calls_;
    return inner_->look(scene);
  }
  std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const override {
    return inner_->timeModel(bin_delay_s);
  }

 private:
  std::unique_ptr<SimulatedStation> inner_;
  std::atomic<int>& calls_;
};

}  // namespace

class ConsoleReplayTest : public QObject {
  Q_OBJECT

 private slots:
  void replayShowsTheStoredFramesAndTouchesNoDevice() {
    QTemporaryDir dir;
    std::atomic<int> calls{0};
    const std::filesystem::path db = dir.filePath("runs.sqlite").toStdString();
    RunEngine engine(
        EngineOptions{[&calls] { return std::make_unique<CountingStation>(calls); }, db});
    MainWindow window(engine, WindowOptions{dir.filePath("busboy.ini"), false, {}});
    window.show();
    window.generateTable(Tier::One, 3);
    window.planPanel()->setChoice(PolicyChoice{"consolidate", 0.0, 60.0, 3, RunMode::Auto, 1.0});
    RunEndCount ended(engine);
    QVERIFY(window.startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    engine.waitIdle();
    QTRY_VERIFY_WITH_TIMEOUT(window.action("startAction")->isEnabled(), kWaitMs);
    const int calls_before = calls.load();
    const JointVector arm_before = engine.devices().arm_state.value().joints;

    std::vector<LoggedFrame> frames;
    std::vector<LoggedAction> actions;
    {
      const RunDatabase read(db);
      frames = readFrames(read, engine.lastRunId());
      actions = readActions(read, engine.lastRunId());
    }
    QVERIFY(actions.size() >= 2);
    QVERIFY(window.openReplay(engine.lastRunId()));
    QVERIFY(window.banner()->isVisible());
    QVERIFY(window.banner()->isNotice());
    QVERIFY(window.banner()->text().contains("nothing is sent to any device"));
    QVERIFY(!window.action("startAction")->isEnabled());
    QVERIFY(!window.planPanel()->startButton()->isEnabled());
    QVERIFY(!window.action("generateAction")->isEnabled());

    const auto shown_frame = [&] {
      return window.cameraView()->sighting() ? window.cameraView()->sighting()->frame : nullptr;
    };
    const auto stored_frame = [&](std::size_t action) {
      const int seq = actions.at(action).frame.value();
      return readFrame(FrameStore::locate(db, frames.at(static_cast<std::size_t>(seq)).folder));
    };
    QTRY_VERIFY_WITH_TIMEOUT(!window.replay()->frameLoading() && shown_frame(), kWaitMs);
    QVERIFY(shown_frame()->color == stored_frame(0).color);
    QVERIFY(shown_frame()->depth_mm == stored_frame(0).depth_mm);
    QVERIFY(window.planPanel()->offeredText().contains(
        QString::fromStdString(actions[0].action).left(20)));

    // Forward by the button, back by the timeline.
    QTest::mouseClick(window.replayBar()->nextButton(), Qt::LeftButton);
    QCOMPARE(window.replay()->step(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!window.replay()->frameLoading() && shown_frame(), kWaitMs);
    QVERIFY(shown_frame()->color == stored_frame(1).color);
    QVERIFY(shown_frame()->color != stored_frame(0).color);
    QVERIFY(
        window.replayBar()->stepText().startsWith(QString("action 2 of %1").arg(actions.size())));
    window.replayBar()->timeline()->setValue(0);
    QCOMPARE(window.replay()->step(), 0);
    QVERIFY(!window.replayBar()->previousButton()->isEnabled());

    // The current detector on the recorded frame: the same detector finds the same table.
    QTRY_VERIFY_WITH_TIMEOUT(window.replayBar()->rerunButton()->isEnabled(), kWaitMs);
    QSignalSpy rerun(window.replay(), &ReplayController::perceptionRerun);
    QTest::mouseClick(window.replayBar()->rerunButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(rerun.count() == 1, kWaitMs);
    QVERIFY2(window.replayBar()->notes().contains("no differences"),
             qPrintable(window.replayBar()->notes()));

    // Nothing reached the station or the arm while replaying.
    QCOMPARE(calls.load(), calls_before);
    QVERIFY(engine.devices().arm_state.value().joints == arm_before);
    QVERIFY(!engine.runGoing());

    QTest::mouseClick(window.replayBar()->closeButton(), Qt::LeftButton);
    QVERIFY(!window.replay()->active());
    QVERIFY(!window.banner()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(window.action("startAction")->isEnabled(), kWaitMs);
  }

  // The "done when": a Tier 2 run in the console and busboy-eval's batch runs in the
  // same file sit side by side in the History dock; the charts, compare, replay and both reports
  // work on them.
  void aLiveRunAndABatchEvaluationInOneHistory() {
    QTemporaryDir dir;
    Console c(dir);
    c.window->generateTable(Tier::Two, 3);
    c.window->planPanel()->setChoice(PolicyChoice{"consolidate", 0.0, 60.0, 3, RunMode::Auto, 1.0});
    RunEndCount ended(*c.engine);
    QVERIFY(c.window->startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    const std::int64_t live = c.engine->lastRunId();
    QProcess eval;
    eval.setProcessChannelMode(QProcess::MergedChannels);
    eval.start(BUSBOY_EVAL_EXE,
               {"--tiers", "2", "--scenes", "20", "--db", QString::fromStdString(c.db.string())});
    QVERIFY(eval.waitForFinished(kWaitMs));
    QVERIFY2(eval.exitCode() == 0, eval.readAll().constData());

    HistoryPanel* history = c.window->historyPanel();
    QSignalSpy reloaded(history, &HistoryPanel::reloaded);
    history->reload();
    QTRY_VERIFY_WITH_TIMEOUT(reloaded.count() >= 1 && !history->loading(), kWaitMs);
    const HistoryBrowser& b = history->browser();
    QCOMPARE(static_cast<int>(b.rowCount()), 1 + 3 * 20);  // random, pull and stack on 20 scenes
    int batch = 0;
    for (const RunSummary& r : b.runs()) batch += r.source == "batch" ? 1 : 0;
    QCOMPARE(batch, 60);
    QVERIFY(b.find(live) && b.find(live)->source == "live" &&
            b.find(live)->table_label == "Tier 2, seed 3");
    // The charts: four policies on Tier 2, each batch policy over its 20 runs.
    const PerPolicyChart& per_policy = b.charts().per_policy;
    QCOMPARE(static_cast<int>(per_policy.policies.size()), 4);
    QVERIFY(per_policy.find("Tier 2", "stack") &&
            per_policy.find("Tier 2", "stack")->time_s.count == 20);
    QVERIFY(per_policy.find("Tier 2", "consolidate")->time_s.count == 1);

    // Compare the live run with a batch run of the same scene seed.
    const std::int64_t batch_run = b.row(1).id;
    history->selectRuns({live, batch_run});
    QVERIFY(history->compareSelected() != nullptr);

    // Both reports: the filtered runs' and the live run's.
    QSignalSpy written(c.window->reporter(), &HistoryReporter::written);
    history->selectRuns({});
    const QString all = dir.filePath("history.html");
    QVERIFY(c.window->writeReport(all));
    QTRY_VERIFY_WITH_TIMEOUT(written.count() == 1, kWaitMs);
    QVERIFY2(written.at(0).at(0).toBool(), qPrintable(written.at(0).at(1).toString()));
    const std::string html = readText(all.toStdString());
    for (const RunSummary& r : b.runs())
      QVERIFY(html.find("<td>run " + std::to_string(r.id) + "</td>") != std::string::npos);
    QVERIFY(QFileInfo(dir.filePath("history.pdf")).size() > 1000);
    history->selectRuns({live});
    QVERIFY(c.window->writeReport(dir.filePath("run.html")));
    QTRY_VERIFY_WITH_TIMEOUT(written.count() == 2, kWaitMs);
    QVERIFY2(written.at(1).at(0).toBool(), qPrintable(written.at(1).at(1).toString()));
    QVERIFY(QFileInfo(dir.filePath("run.pdf")).exists());

    // And the replay of the live run from the History dock.
    emit history->replayRequested(live);
    QVERIFY(c.window->replay()->active());
    QTRY_VERIFY_WITH_TIMEOUT(!c.window->replay()->frameLoading(), kWaitMs);
    QVERIFY(c.window->cameraView()->sighting() && c.window->cameraView()->sighting()->frame);
    // A batch run has no frames: its replay says so and still shows its decisions.
    c.window->closeReplay();
    QVERIFY(c.window->openReplay(batch_run));
    QVERIFY(!c.window->replay()->current().problems.empty());
  }

  void aReplayIsRefusedWhileARunGoesOn() {
    QTemporaryDir dir;
    Console c(dir);
    c.window->generateTable(Tier::Cups0, 1);
    c.window->planPanel()->setChoice(PolicyChoice{"random", 0.0, 60.0, 1, RunMode::Step, 1.0});
    QVERIFY(c.window->startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(c.awaiting(0), kWaitMs);
    QVERIFY(!c.window->openReplay(c.engine->lastRunId()));
    QVERIFY(!c.window->replay()->active());
    QVERIFY(!c.window->openReplay(999));  // and there is no such run either
  }
};

}  // namespace busboy::test

QTEST_MAIN(busboy::test::ConsoleReplayTest)
#include "test_console_replay.moc"
