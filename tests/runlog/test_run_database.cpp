// The run database's schema: a version-1 file upgraded in place with its runs kept, a new file at
// the current version, a newer file refused naming the versions this build reads; runs written
// by a live writer left alone, events and frames read back, transactions rolled back.
#include "run_database.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QVariant>

#include "../support/temp_dir.h"
#include "../support/version1_run_log.h"
#include "model/scene_file.h"
#include "planning/action_json.h"
#include "run_log.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using test::TempDir;

// Runs literal SQL on a file through a connection of its own.
void execOn(const fs::path& file, const std::vector<std::string>& statements) {
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "literal");
    db.setDatabaseName(QString::fromStdString(file.string()));
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    for (const std::string& sql : statements)
      ASSERT_TRUE(q.exec(QString::fromStdString(sql))) << sql;
    db.close();
  }
  QSqlDatabase::removeDatabase("literal");
}

// A file as busboy 0.1's console wrote it: schema version 1, one finished run with two actions
// and one left running by a console that died.
void writeVersion1(const fs::path& file) {
  std::vector<std::string> statements(test::kVersion1RunLog.begin(), test::kVersion1RunLog.end());
  statements.insert(
      statements.end(),
      {
          "INSERT INTO runs (id, started_at, status, policy, parameters, mode, seed, scene, cell) VALUES"
          " (2, '2026-12-01T10:00:00.000Z', 'running', 'random', '{}', 'step', '8', '{}', 'simulated cell (twin)')",
          "INSERT INTO actions VALUES (1, 1, 1, 'stack-grasp ...', 'stack-grasp', 'pairs', NULL, 31.0, 'succeeded',"
          " 'auto')",
      });
  execOn(file, statements);
}

TEST(RunDatabase, AVersion1FileIsUpgradedInPlaceKeepingItsRuns) {
  const TempDir dir;
  const fs::path file = dir.path() / "old.sqlite";
  writeVersion1(file);
  RunLog log(file);
  EXPECT_EQ(log.versionOnOpen(), 1);
  EXPECT_EQ(log.interruptedOnOpen(), 1);  // the run a dead console left running
  const std::vector<LoggedRun> runs = log.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].policy, "stack");
  EXPECT_EQ(runs[1].source, "live");
  EXPECT_TRUE(runs[1].simulated);
  EXPECT_DOUBLE_EQ(runs[1].time_s, 61.5);
  EXPECT_FALSE(runs[1].tier.has_value());
  EXPECT_TRUE(runs[1].batch.is_null());
  EXPECT_EQ(runs[0].status, "interrupted");
  const std::vector<LoggedAction> actions = log.actions(1);
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[1].kind, "stack-grasp");
  EXPECT_TRUE(actions[1].action_json.is_null());
  EXPECT_FALSE(actions[1].frame.has_value());
  EXPECT_TRUE(log.events(1).empty());
  // The upgraded file takes the new rows.
  const std::int64_t id = log.beginRun(RunStart{});
  log.recordEvent(id, RunEventKind::Pause, 1.5, "paused by the operator");
  EXPECT_EQ(log.events(id).size(), 1u);
}

TEST(RunDatabase, ANewFileStartsAtTheCurrentVersion) {
  const TempDir dir;
  RunDatabase db(dir.path() / "new.sqlite");
  EXPECT_EQ(db.versionOnOpen(), 0);
  QSqlQuery q = db.query();
  ASSERT_TRUE(q.exec("SELECT value FROM meta WHERE key = 'schema_version'") && q.next());
  EXPECT_EQ(q.value(0).toInt(), kRunLogSchemaVersion);
  RunDatabase again(dir.path() / "new.sqlite");
  EXPECT_EQ(again.versionOnOpen(), kRunLogSchemaVersion);
}

TEST(RunDatabase, ANewerFileIsRefusedNamingTheVersionsThisBuildReads) {
  const TempDir dir;
  const fs::path file = dir.path() / "future.sqlite";
  execOn(file, {"CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
                "INSERT INTO meta VALUES ('schema_version', '3')"});
  try {
    RunDatabase db(file);
    FAIL() << "opened a version 3 file";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(),
                HasSubstr("schema version 3, newer than this busboy, which reads versions 1 to 2"));
  }
  // Refused means untouched.
  execOn(file, {"UPDATE meta SET value = value WHERE key = 'schema_version'"});
}

TEST(RunDatabase, AMetaTableOfSomethingElseIsRefused) {
  const TempDir dir;
  const fs::path file = dir.path() / "other.sqlite";
  execOn(file, {"CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
                "INSERT INTO meta VALUES ('schema_version', 'banana')"});
  EXPECT_THROW({ RunDatabase db(file); }, RunLogError);
}

// Found by tests/fuzz/fuzz_run_database: the fuzzer's file (the seed live.sqlite with run 1's
// seed text turned into ' ', kept in tests/fuzz/corpus/fuzz_run_database/) made the replay's
// readRuns throw std::invalid_argument out of std::stoull.
TEST(RunDatabase, ARunWhoseSeedIsNoNumberIsRefusedNamingTheRunAndTheSeed) {
  const TempDir dir;
  const fs::path file = dir.path() / "corrupt.sqlite";
  writeVersion1(file);
  execOn(file, {"UPDATE runs SET seed = ' ' WHERE id = 1"});
  const RunDatabase db(file);
  try {
    (void)readRuns(db);
    FAIL() << "read a run whose seed is ' '";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ": run 1: seed ' ' is not a whole number"));
  }
  EXPECT_THROW((void)readRun(db, 1), RunLogError);
  EXPECT_EQ(readRun(db, 2)->seed, 8u);  // the other run reads as before
}

TEST(RunDatabase, ARunALiveWriterHoldsIsNotMarkedInterrupted) {
  const TempDir dir;
  const fs::path file = dir.path() / "runs.sqlite";
  RunLog console(file);
  const std::int64_t id = console.beginRun(RunStart{});
  RunLog second(file);  // another console, or busboy-eval, on the same file
  EXPECT_EQ(second.interruptedOnOpen(), 0);
  EXPECT_EQ(second.run(id)->status, "running");
  console.endRun(id, RunState::Done, RunMetrics{});
  EXPECT_EQ(second.run(id)->status, "done");
}

TEST(RunDatabase, EventsAndFramesReadBackInOrder) {
  const TempDir dir;
  RunLog log(dir.path() / "runs.sqlite");
  const std::int64_t id = log.beginRun(RunStart{});
  log.recordEvent(id, RunEventKind::Fault, 2.0, "arm: protective stop");
  log.recordEvent(id, RunEventKind::Acknowledge, 5.0, "faulted -> paused");
  LoggedFrame f;
  f.seq = 0;
  f.folder = "runs.frames/run-000001/frame-000";
  f.camera = {{"fx", 645.7}};
  f.detections = "{\"items\": []}";
  f.perceived = "{}";
  log.recordFrame(id, f);
  log.setFrameBytes(id, 0, 12345);
  const std::vector<LoggedEvent> events = log.events(id);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, "fault");
  EXPECT_EQ(events[0].text, "arm: protective stop");
  EXPECT_EQ(events[1].seq, 1);
  EXPECT_EQ(events[1].kind, "acknowledge");
  EXPECT_DOUBLE_EQ(events[1].run_s, 5.0);
  const std::vector<LoggedFrame> frames = log.frames(id);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].folder, f.folder);
  EXPECT_DOUBLE_EQ(frames[0].camera["fx"].get<double>(), 645.7);
  EXPECT_EQ(frames[0].bytes, 12345);
  EXPECT_THROW(log.recordFrame(id, f), RunLogError);  // one frame per decision
}

TEST(RunDatabase, AnActionKeepsItsActionJointsFrameAndStart) {
  const TempDir dir;
  RunLog log(dir.path() / "runs.sqlite");
  const TableState scene = generateScene(Tier::One, 3);
  const std::int64_t id = log.beginRun(RunStart{});
  ActionRecord r;
  r.index = 0;
  r.decision = Decision{
      PullGrasp{Pull{"cup-1", "cup-2", {0.1, 0.2, 0.03}, 0.5, {0.15, 0.2, 0.03}, 0.5, {0.05, 0.0}},
                Grasp{{"cup-1", "cup-2"}, GraspPose{{0.12, 0.2, 0.08}, 1.25}}},
      "pair", nullptr};
  r.measured_s = 12.5;
  r.effects.binned = {"cup-1", "cup-2"};
  log.recordAction(id, r, 4, JointVector{0.1, -1.2, 1.3, -1.6, -1.57, 0.25}, 40.0);
  const LoggedAction a = log.actions(id).at(0);
  EXPECT_TRUE(actionFromJson(a.action_json, "test") == r.decision.action);
  EXPECT_EQ(a.frame, 4);
  ASSERT_TRUE(a.arm_q.has_value());
  EXPECT_DOUBLE_EQ((*a.arm_q)[5], 0.25);
  EXPECT_EQ(a.started_s, 40.0);
  EXPECT_EQ(a.effects, (std::vector<std::string>{"cup-1 binned", "cup-2 binned"}));
}

TEST(RunDatabase, ATransactionNotCommittedLeavesNothing) {
  const TempDir dir;
  RunLog log(dir.path() / "runs.sqlite");
  {
    RunLog::Transaction t(log);
    log.beginRun(RunStart{});
  }
  EXPECT_TRUE(log.runs().empty());
  {
    RunLog::Transaction t(log);
    RunStart batch;
    batch.source = RunSource::Batch;
    batch.tier = 4;
    batch.scene_index = 17;
    batch.batch = {{"scenes", 20}};
    log.beginRun(batch);
    t.commit();
  }
  const LoggedRun r = log.runs().at(0);
  EXPECT_EQ(r.source, "batch");
  EXPECT_EQ(r.tier, 4);
  EXPECT_EQ(r.scene_index, 17);
  EXPECT_EQ(r.batch["scenes"], 20);
}

}  // namespace
}  // namespace busboy
