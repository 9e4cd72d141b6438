// Reading a run database for the History dock: every run's summary and its action counts in
// two queries, nothing marked interrupted, a version-1 file's timeline, compare, and deleting
// runs with their rows and frame folders.
#include "run_history.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QSqlDatabase>
#include <QSqlQuery>

#include <fstream>

#include "../support/temp_dir.h"
#include "literal_database.h"
#include "run_comparison.h"
#include "run_log.h"

namespace busboy {
namespace {

using test::LiteralDatabase;
using test::RunRow;
using test::TempDir;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(RunHistory, ReadsEveryRunNewestFirstWithItsActionsPerPrimitive) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  RunRow a;
  a.policy = "consolidate";
  a.time_s = 55.5;
  a.opt = 2.25;
  a.source = "batch";
  a.simulated = false;
  const std::int64_t first = db.addRun(a);
  db.addAction(first, 0, "multi-grasp", 10.0);
  db.addAction(first, 1, "stack-grasp", 12.0);
  db.addAction(first, 2, "stack-grasp", 11.0);
  db.addAction(first, 3, "grasp", 0.0, "skipped", "skipped");
  db.addAction(first, 4, "pull", 3.0);
  db.addAction(first, 5, "pull-grasp", 9.0);
  db.addAction(first, 6, "stack", 4.0, "failed");
  db.addAction(first, 7, "wave", 1.0);  // a kind this build does not know
  RunRow b;
  b.tier = std::nullopt;
  b.table_label = "kitchen.json";
  b.status = "interrupted";
  b.time_s = std::nullopt;
  b.opt = std::nullopt;
  const std::int64_t second = db.addRun(b);
  db.addAction(second, 0, "grasp", 8.0);

  const RunHistory history(path);
  const std::vector<RunSummary> runs = history.readRuns();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, second);
  EXPECT_EQ(runs[1].id, first);
  const RunSummary& r = runs[1];
  EXPECT_EQ(r.policy, "consolidate");
  EXPECT_EQ(r.status, "done");
  EXPECT_EQ(r.source, "batch");
  EXPECT_FALSE(r.simulated);
  EXPECT_EQ(r.tier, 4);
  EXPECT_EQ(r.table_label, "Tier 2, seed 1");
  EXPECT_EQ(r.time_s, 55.5);
  EXPECT_EQ(r.opt, 2.25);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.elapsed_s, 1.5);
  EXPECT_EQ(r.started_ms, 1714557600000);  // 2024-05-01T10:00:00Z
  EXPECT_EQ(r.day, parseIsoDay("2024-05-01"));
  EXPECT_EQ(r.counts[Primitive::Grasp], 0);
  EXPECT_EQ(r.counts[Primitive::MultiGrasp], 1);
  EXPECT_EQ(r.counts[Primitive::Pull], 1);
  EXPECT_EQ(r.counts[Primitive::Stack], 1);
  EXPECT_EQ(r.counts[Primitive::PullGrasp], 1);
  EXPECT_EQ(r.counts[Primitive::StackGrasp], 2);
  EXPECT_EQ(r.counts.skipped, 1);
  EXPECT_EQ(r.counts.other, 1);
  EXPECT_FALSE(runs[0].tier);
  EXPECT_FALSE(runs[0].time_s);  // interrupted before its end: no figures
  EXPECT_FALSE(runs[0].opt);
  EXPECT_EQ(runs[0].counts[Primitive::Grasp], 1);
}

TEST(RunHistory, LooksWithoutMarkingARunningRunInterrupted) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  RunRow going;
  going.status = "running";
  const std::int64_t id = db.addRun(going);
  {
    const RunHistory history(path);
    ASSERT_EQ(history.readRuns().size(), 1u);
    EXPECT_EQ(history.readRuns()[0].status, "running");
  }
  EXPECT_EQ(
      db.count("SELECT COUNT(*) FROM runs WHERE status = 'running' AND id = " + std::to_string(id)),
      1);
}

TEST(RunHistory, AVersionOneFileIsUpgradedAndItsTimelineStartsAddUp) {
  const TempDir dir;
  const fs::path path = dir.path() / "old.sqlite";
  {
    QSqlDatabase old = QSqlDatabase::addDatabase("QSQLITE", "history-test-v1");
    old.setDatabaseName(QString::fromStdString(path.string()));
    ASSERT_TRUE(old.open());
    QSqlQuery q(old);
    for (
        const char* sql : {
            "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
            "INSERT INTO meta VALUES ('schema_version', '1')",
            "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, started_at TEXT NOT NULL, ended_at TEXT,"
            " status TEXT NOT NULL, policy TEXT NOT NULL, parameters TEXT NOT NULL, mode TEXT NOT NULL,"
            " seed TEXT NOT NULL, scene TEXT NOT NULL, cell TEXT NOT NULL, time_s REAL, actions INTEGER,"
            " trips INTEGER, binned INTEGER, dropped INTEGER, left_on_table INTEGER, failures INTEGER, opt REAL,"
            " cleared INTEGER, fault TEXT)",
            "CREATE TABLE actions (run_id INTEGER NOT NULL REFERENCES runs(id), row INTEGER NOT NULL,"
            " action_index INTEGER NOT NULL, action TEXT NOT NULL, kind TEXT NOT NULL, reason TEXT NOT NULL,"
            " predicted_s REAL, measured_s REAL NOT NULL, outcome TEXT NOT NULL, decided_by TEXT NOT NULL,"
            " PRIMARY KEY (run_id, row))",
            "INSERT INTO runs (started_at, ended_at, status, policy, parameters, mode, seed, scene, cell, time_s,"
            " actions, trips, binned, dropped, left_on_table, failures, opt, cleared) VALUES"
            " ('2023-12-31T23:59:59.999Z', '2024-01-01T00:01:00Z', 'done', 'pull', '{}', 'auto', '3', '{}', 'sim',"
            " 7.5, 2, 2, 3, 0, 0, 0, 1.5, 1)",
            "INSERT INTO actions VALUES (1, 0, 0, 'grasp cup-1', 'grasp', 'r', NULL, 2.5, 'succeeded', 'auto')",
            "INSERT INTO actions VALUES (1, 1, 1, 'grasp cup-2', 'grasp', 'r', NULL, 0.0, 'skipped', 'skipped')",
            "INSERT INTO actions VALUES (1, 2, 1, 'pull-grasp', 'pull-grasp', 'r', NULL, 5.0, 'succeeded', 'approved')",
        }) {
      ASSERT_TRUE(q.exec(sql)) << sql;
    }
    old.close();
  }
  QSqlDatabase::removeDatabase("history-test-v1");
  const RunHistory history(path);
  const std::vector<RunSummary> runs = history.readRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].source, "live");
  EXPECT_TRUE(runs[0].simulated);
  EXPECT_EQ(runs[0].day, parseIsoDay("2023-12-31"));
  const std::vector<TimelineAction> timeline = history.readTimeline(runs[0].id);
  ASSERT_EQ(timeline.size(), 3u);
  EXPECT_EQ(timeline[0].started_s, 0.0);
  EXPECT_EQ(timeline[1].started_s, 2.5);
  EXPECT_EQ(timeline[2].started_s, 2.5);
  EXPECT_EQ(timeline[2].kind, "pull-grasp");
  EXPECT_EQ(timeline[2].decided_by, "approved");
}

TEST(RunHistory, ComparesRunsSideBySide) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  RunRow a;
  a.policy = "random";
  a.time_s = 120.0;
  a.opt = 1.0;
  a.parameters = R"({"bin_delay_s":0.0})";
  RunRow b;
  b.policy = "consolidate";
  b.time_s = 80.4;
  b.opt = 2.5;
  b.parameters = R"({"bin_delay_s":2.0,"drop_penalty_s":60.0})";
  const std::int64_t ra = db.addRun(a);
  const std::int64_t rb = db.addRun(b);
  db.addAction(ra, 0, "grasp", 10.0, "succeeded", "auto", 0.0);
  db.addAction(ra, 1, "grasp", 11.0, "empty grasp", "auto", 10.0);
  db.addAction(rb, 0, "stack-grasp", 20.0, "succeeded", "approved", 0.0);
  db.addAction(rb, 1, "grasp", 0.0, "skipped", "skipped", 20.0);
  db.addAction(rb, 2, "multi-grasp", 15.5, "succeeded", "approved", 20.0);

  const RunHistory history(path);
  const RunComparison c = compareRuns(history.readDetails({rb, ra}));
  EXPECT_THAT(c.runs, ElementsAre(rb, ra));
  ASSERT_NE(c.metric("Policy"), nullptr);
  EXPECT_THAT(c.metric("Policy")->values, ElementsAre("consolidate", "random"));
  EXPECT_THAT(c.metric("Time (s)")->values, ElementsAre("80.4", "120.0"));
  EXPECT_THAT(c.metric("OpT")->values, ElementsAre("2.50", "1.00"));
  EXPECT_THAT(c.metric("bin_delay_s")->values, ElementsAre("2.0", "0.0"));
  EXPECT_THAT(c.metric("drop_penalty_s")->values, ElementsAre("60.0", "-"));
  ASSERT_EQ(c.primitives.size(), kPrimitiveCount + 1);
  EXPECT_EQ(c.primitives[0].name, "grasp");
  EXPECT_THAT(c.primitives[0].counts, ElementsAre(0, 2));
  EXPECT_EQ(c.primitives[1].name, "multi-grasp");
  EXPECT_THAT(c.primitives[1].counts, ElementsAre(1, 0));
  EXPECT_EQ(c.primitives[5].name, "stack-grasp");
  EXPECT_THAT(c.primitives[5].counts, ElementsAre(1, 0));
  EXPECT_EQ(c.primitives[6].name, "skipped");
  EXPECT_THAT(c.primitives[6].counts, ElementsAre(1, 0));
  ASSERT_EQ(c.timelines.size(), 2u);
  ASSERT_EQ(c.timelines[0].size(), 3u);
  EXPECT_EQ(c.timelines[0][2].kind, "multi-grasp");
  EXPECT_EQ(c.timelines[0][2].started_s, 20.0);
  EXPECT_EQ(c.timelines[0][2].measured_s, 15.5);
  EXPECT_EQ(c.timelines[1][1].outcome, "empty grasp");
  EXPECT_EQ(c.longest_s, 35.5);
}

TEST(RunHistory, CompareNeedsTwoRunsThatExist) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  const std::int64_t id = db.addRun(RunRow{});
  const RunHistory history(path);
  try {
    (void)compareRuns(history.readDetails({id}));
    FAIL() << "one run compared";
  } catch (const HistoryError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least two runs"));
  }
  try {
    (void)history.readDetails({id, 999});
    FAIL() << "a missing run read";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("no run 999"));
  }
}

TEST(RunHistory, DeletesRunsWithTheirRowsAndFrameFolders) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  const std::int64_t gone = db.addRun(RunRow{});
  const std::int64_t kept = db.addRun(RunRow{});
  for (const std::int64_t run : {gone, kept}) {
    db.addAction(run, 0, "grasp", 1.0);
    db.addAction(run, 1, "pull", 1.0);
    db.addEvent(run, 0, "pause");
    for (int seq = 0; seq < 2; ++seq) {
      char folder[64];
      std::snprintf(folder, sizeof folder, "runs.frames/run-%06lld/frame-%03d",
                    static_cast<long long>(run), seq);
      db.addFrame(run, seq, folder);
      fs::create_directories(dir.path() / folder);
      std::ofstream(dir.path() / folder / "colour.png") << "png";
    }
  }
  // A half-written frame without a row, and a row pointing outside the frames (never followed).
  fs::create_directories(dir.path() / "runs.frames" / "run-000001" / "frame-002.partial");
  db.addFrame(gone, 5, "../outside");
  fs::create_directories(dir.path().parent_path() / "outside");

  RunHistory history(path);
  const DeletedRuns deleted = history.deleteRuns({gone, 12345});
  EXPECT_EQ(deleted.runs, 1);
  EXPECT_EQ(deleted.actions, 2);
  EXPECT_EQ(deleted.events, 1);
  EXPECT_EQ(deleted.frames, 3);
  EXPECT_EQ(deleted.folders, 2);
  EXPECT_TRUE(deleted.problems.empty());
  const std::vector<RunSummary> runs = history.readRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].id, kept);
  const std::string of_gone = " WHERE run_id = " + std::to_string(gone);
  EXPECT_EQ(db.count("SELECT COUNT(*) FROM actions" + of_gone), 0);
  EXPECT_EQ(db.count("SELECT COUNT(*) FROM events" + of_gone), 0);
  EXPECT_EQ(db.count("SELECT COUNT(*) FROM frames" + of_gone), 0);
  EXPECT_EQ(db.count("SELECT COUNT(*) FROM actions"), 2);
  EXPECT_FALSE(fs::exists(dir.path() / "runs.frames" / "run-000001"));
  EXPECT_TRUE(fs::exists(dir.path() / "runs.frames" / "run-000002" / "frame-001" / "colour.png"));
  EXPECT_TRUE(fs::exists(dir.path().parent_path() / "outside"));
  fs::remove(dir.path().parent_path() / "outside");
}

TEST(RunHistory, ARunningRunIsNotDeletedNorAnyOther) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  const std::int64_t done = db.addRun(RunRow{});
  RunRow going;
  going.status = "running";
  const std::int64_t running = db.addRun(going);
  db.addAction(done, 0, "grasp", 1.0);
  RunHistory history(path);
  try {
    (void)history.deleteRuns({done, running});
    FAIL() << "a running run deleted";
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("run " + std::to_string(running) + " is still running"));
  }
  EXPECT_EQ(history.readRuns().size(), 2u);
  EXPECT_EQ(db.count("SELECT COUNT(*) FROM actions"), 1);
}

TEST(RunHistory, ReadsWhatTheRunLogWrote) {
  const TempDir dir;
  const fs::path path = dir.path() / "runs.sqlite";
  std::int64_t id = 0;
  {
    RunLog log(path);
    RunStart start;
    start.policy = "consolidate";
    start.source = RunSource::Batch;
    start.tier = 3;
    start.scene_index = 4;
    start.table_label = "Tier 1, scene 4";
    id = log.beginRun(start);
    RunMetrics m;
    m.time_s = 42.0;
    m.opt = 1.75;
    m.trips = 4;
    m.binned = 7;
    log.endRun(id, RunState::Done, m);
  }
  const RunHistory history(path);
  const std::vector<RunSummary> runs = history.readRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].id, id);
  EXPECT_EQ(runs[0].source, "batch");
  EXPECT_EQ(runs[0].tier, 3);
  EXPECT_EQ(runs[0].scene_index, 4);
  EXPECT_EQ(runs[0].table_label, "Tier 1, scene 4");
  EXPECT_EQ(runs[0].time_s, 42.0);
  EXPECT_EQ(runs[0].opt, 1.75);
  EXPECT_EQ(runs[0].status, "done");
  EXPECT_TRUE(runs[0].started_ms.has_value());
}

TEST(RunSummaryText, IsoTimesAndDaysReadInUtc) {
  EXPECT_EQ(parseIsoUtcMs("1970-01-01T00:00:00Z"), 0);
  EXPECT_EQ(parseIsoUtcMs("1970-01-02T00:00:01.5Z"), 86'401'500);
  EXPECT_EQ(parseIsoUtcMs("2024-05-01T10:00:00.123+00:00"), 1714557600123);
  EXPECT_EQ(parseIsoUtcMs("2024-05-01"), 1714521600000);
  EXPECT_FALSE(parseIsoUtcMs("2024-05-01T10:00:00+02:00"));
  EXPECT_FALSE(parseIsoUtcMs("2024-02-30T10:00:00Z"));
  EXPECT_FALSE(parseIsoUtcMs("yesterday"));
  EXPECT_EQ(parseIsoDay("1970-01-11"), 10);
  EXPECT_EQ(isoDay(19844), "2024-05-01");
  EXPECT_EQ(parseIsoDay(isoDay(19844)), 19844);
  EXPECT_EQ(utcDay(-1), -1);
  EXPECT_EQ(utcDay(86'399'999), 0);
  EXPECT_EQ(tierGroup(4), "Tier 2");
  EXPECT_EQ(tierGroup(0), "Tier 0-cups");
  EXPECT_EQ(tierGroup(std::nullopt), "no tier");
  EXPECT_EQ(parsePrimitive("stack-grasp"), Primitive::StackGrasp);
  EXPECT_FALSE(parsePrimitive("wave"));
}

}  // namespace
}  // namespace busboy
