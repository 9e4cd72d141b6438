// The run log: a run and its actions written and read back, a real clearing run logged action by
// action, runs left running marked interrupted, another schema version refused, bad paths named.
#include "run_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QSqlDatabase>
#include <QSqlQuery>

#include <filesystem>
#include <fstream>

#include "../support/temp_dir.h"
#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "model/scene_file.h"
#include "run/clearing_run.h"
#include "scenario/tiers.h"
#include "sim/simulated_cell.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using test::TempDir;

RunStart startOf(const TableState& scene) {
  RunStart s;
  s.policy = "consolidate";
  s.parameters = {{"bin_delay_s", 0.0}, {"drop_penalty_s", 60.0}};
  s.mode = RunMode::Approve;
  s.seed = 18446744073709551557ULL;  // above the largest signed 64-bit value: kept exactly
  s.scene = scene;
  s.cell = "simulated cell";
  return s;
}

ActionRecord recordOf(int index, const TableState& scene, DecidedBy how) {
  ActionRecord r;
  r.index = index;
  r.decision = Decision{Grasp{{scene.stack(0).bottom().id}, GraspPose{}}, "because", nullptr};
  r.how = how;
  r.predicted_s = 9.5;
  r.measured_s = 10.25;
  return r;
}

TEST(RunLog, ARunAndItsActionsReadBackAsWritten) {
  const TempDir dir;
  const TableState scene = generateScene(Tier::One, 3);
  RunLog log(dir.path() / "sub" / "runs.sqlite");  // the folder is made
  EXPECT_EQ(log.interruptedOnOpen(), 0);
  const std::int64_t run = log.beginRun(startOf(scene));
  ASSERT_EQ(log.runs().size(), 1u);
  EXPECT_EQ(log.runs()[0].status, "running");
  log.recordAction(run, recordOf(0, scene, DecidedBy::Approved));
  SkippedAction skipped{1, Decision{Grasp{{"cup-9"}, GraspPose{}}, "skipped one", nullptr}};
  log.recordSkip(run, skipped);
  ActionRecord empty = recordOf(1, scene, DecidedBy::Approved);
  empty.execution.status = ExecutionStatus::Failed;
  empty.execution.empty_grasp = true;
  empty.predicted_s.reset();
  log.recordAction(run, empty);
  RunMetrics m;
  m.actions = 2;
  m.trips = 1;
  m.binned = 1;
  m.left_on_table = 11;
  m.failures = 11;
  m.time_s = 20.5;
  m.opt = 1.0;
  log.endRun(run, RunState::Aborted, m);

  const std::vector<LoggedRun> runs = log.runs();
  ASSERT_EQ(runs.size(), 1u);
  const LoggedRun& r = runs[0];
  EXPECT_EQ(r.id, run);
  EXPECT_EQ(r.status, "aborted");
  EXPECT_EQ(r.policy, "consolidate");
  EXPECT_EQ(r.parameters.at("drop_penalty_s"), 60.0);
  EXPECT_EQ(r.mode, "approve");
  EXPECT_EQ(r.seed, 18446744073709551557ULL);
  EXPECT_EQ(parseScene(r.scene, "runs.scene").state, scene);
  EXPECT_EQ(r.cell, "simulated cell");
  EXPECT_EQ(r.actions, 2);
  EXPECT_EQ(r.binned, 1);
  EXPECT_EQ(r.left_on_table, 11);
  EXPECT_DOUBLE_EQ(r.time_s, 20.5);
  EXPECT_FALSE(r.cleared);
  EXPECT_FALSE(r.started_at.empty());
  EXPECT_GE(r.ended_at, r.started_at);

  const std::vector<LoggedAction> actions = log.actions(run);
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].row, 0);
  EXPECT_EQ(actions[0].decided_by, "approved");
  EXPECT_EQ(actions[0].outcome, "succeeded");
  EXPECT_EQ(actions[0].kind, "grasp");
  EXPECT_EQ(actions[0].reason, "because");
  ASSERT_TRUE(actions[0].predicted_s.has_value());
  EXPECT_DOUBLE_EQ(*actions[0].predicted_s, 9.5);
  EXPECT_DOUBLE_EQ(actions[0].measured_s, 10.25);
  EXPECT_EQ(actions[1].decided_by, "skipped");
  EXPECT_EQ(actions[1].outcome, "skipped");
  EXPECT_EQ(actions[1].index, 1);
  EXPECT_FALSE(actions[1].predicted_s.has_value());
  EXPECT_EQ(actions[2].outcome, "empty grasp");
  EXPECT_FALSE(actions[2].predicted_s.has_value());
}

TEST(RunLog, ARunLeftRunningIsInterruptedWhenTheLogOpensAgain) {
  const TempDir dir;
  const fs::path file = dir.path() / "runs.sqlite";
  const TableState scene = generateScene(Tier::Cups0, 1);
  std::int64_t crashed = 0;
  {
    RunLog log(file);
    crashed = log.beginRun(startOf(scene));
    log.recordAction(crashed, recordOf(0, scene, DecidedBy::Auto));
    const std::int64_t finished = log.beginRun(startOf(scene));
    log.endRun(finished, RunState::Done, RunMetrics{});
  }  // the process "crashes": the first run never ends
  RunLog again(file);
  EXPECT_EQ(again.interruptedOnOpen(), 1);
  const std::vector<LoggedRun> runs = again.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].id, crashed);
  EXPECT_EQ(runs[1].status, "interrupted");
  EXPECT_EQ(runs[0].status, "done");
  EXPECT_EQ(again.actions(crashed).size(), 1u);  // its committed action survived
}

TEST(RunLog, AFaultedRunIsLoggedAsFaulted) {
  const TempDir dir;
  RunLog log(dir.path() / "runs.sqlite");
  const std::int64_t run = log.beginRun(startOf(generateScene(Tier::Cups0, 1)));
  RunMetrics m;
  m.fault = "arm: protective stop";
  log.endRun(run, RunState::Aborted, m);
  EXPECT_EQ(log.runs()[0].status, "faulted");
  EXPECT_EQ(log.runs()[0].fault, "arm: protective stop");
  EXPECT_THROW(log.endRun(run + 100, RunState::Done, m), RunLogError);
}

TEST(RunLog, AnotherSchemaVersionIsRefusedWithBothVersionsNamed) {
  const TempDir dir;
  const fs::path file = dir.path() / "runs.sqlite";
  { RunLog log(file); }
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "edit");
    db.setDatabaseName(QString::fromStdString(file.string()));
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    ASSERT_TRUE(q.exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'"));
    db.close();
  }
  QSqlDatabase::removeDatabase("edit");
  try {
    RunLog log(file);
    FAIL() << "opened a version 99 log";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr("schema version 99"));
    EXPECT_THAT(e.what(), HasSubstr("reads versions 1 to 2"));
  }
}

TEST(RunLog, AFileThatIsNoDatabaseIsRefusedWithItsName) {
  const TempDir dir;
  const fs::path file = dir.path() / "not-a-database.sqlite";
  std::ofstream(file)
      << "this is a text file, not SQLite, and long enough to have a header of sorts\n";
  try {
    RunLog log(file);
    FAIL() << "opened a text file";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
  }
}

// Logs a real run as it goes, from the thread that made the log (here the run's own).
class LogWriter final : public RunObserver {
 public:
  LogWriter(RunLog& log, std::int64_t run) : log_(log), run_(run) {}
  void actionEnded(const ActionRecord& record, const RunMetrics&) override {
    log_.recordAction(run_, record);
  }

 private:
  RunLog& log_;
  std::int64_t run_;
};

TEST(RunLog, AClearingRunIsLoggedActionByAction) {
  const TempDir dir;
  RunLog log(dir.path() / "runs.sqlite");
  const TableState scene = generateScene(Tier::One, 5);
  const OutcomeSimulator simulator(defaultPlanningModel(), NoiseModel::off());
  SimulatedCellOptions options;
  options.motion = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  SimulatedCell cell(scene, simulator, 5, options);
  const auto policy = makePolicy("stack");
  RunSettings settings;
  settings.seed = 5;
  ClearingRun run(cell, *policy, settings);
  RunStart start = startOf(scene);
  start.policy = "stack";
  start.mode = RunMode::Auto;
  const std::int64_t id = log.beginRun(start);
  LogWriter writer(log, id);
  run.addObserver(writer);
  const RunMetrics m = run.run();
  log.endRun(id, run.state(), m);
  const LoggedRun logged = log.runs().at(0);
  EXPECT_EQ(logged.status, "done");
  EXPECT_TRUE(logged.cleared);
  EXPECT_EQ(logged.actions, m.actions);
  EXPECT_EQ(logged.trips, m.trips);
  EXPECT_DOUBLE_EQ(logged.opt, m.opt);
  EXPECT_NEAR(logged.time_s, m.time_s, 1e-9);
  const std::vector<LoggedAction> actions = log.actions(id);
  ASSERT_EQ(static_cast<int>(actions.size()), m.actions);
  for (std::size_t i = 0; i < actions.size(); ++i) {
    EXPECT_EQ(actions[i].index, static_cast<int>(i));
    EXPECT_EQ(actions[i].decided_by, "auto");
    EXPECT_EQ(actions[i].action, describe(m.records[i].decision.action));
    EXPECT_NEAR(actions[i].measured_s, m.records[i].measured_s, 1e-9);
  }
}

}  // namespace
}  // namespace busboy
