// A small run database written row by row with SQL, so each test states the runs, actions,
// events and frames it reads back (the schema is the run log's: RunDatabase makes it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <QSqlQuery>
#include <QVariant>

#include "run_database.h"

namespace busboy::test {

struct RunRow {
  std::string started_at = "2024-05-01T10:00:00.000Z";
  std::string status = "done";
  std::string policy = "random";
  std::optional<int> tier = 4;  // Tier::Two
  std::string table_label = "Tier 2, seed 1";
  bool simulated = true;
  std::string source = "live";
  std::optional<double> time_s = 100.0;
  std::optional<double> opt = 1.0;
  int trips = 10;
  int binned = 10;
  int failures = 0;
  std::string cell = "simulated cell (twin)";
  std::string parameters = R"({"bin_delay_s":0.0})";
};

class LiteralDatabase {
 public:
  explicit LiteralDatabase(const std::filesystem::path& path) : db_(path) {}

  std::int64_t addRun(const RunRow& r) {
    QSqlQuery q = db_.query();
    q.prepare(
        "INSERT INTO runs (started_at, ended_at, status, policy, parameters, mode, seed, scene, cell, simulated,"
        " source, tier, table_label, time_s, opt, trips, binned, failures, actions, dropped, left_on_table, cleared,"
        " elapsed_s) VALUES (?, ?, ?, ?, ?, 'auto', '7', '{}', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 0, 0, 0, 1, 1.5)");
    q.addBindValue(QString::fromStdString(r.started_at));
    q.addBindValue(r.status == "running" ? QVariant()
                                         : QVariant(QString::fromStdString(r.started_at)));
    q.addBindValue(QString::fromStdString(r.status));
    q.addBindValue(QString::fromStdString(r.policy));
    q.addBindValue(QString::fromStdString(r.parameters));
    q.addBindValue(QString::fromStdString(r.cell));
    q.addBindValue(r.simulated ? 1 : 0);
    q.addBindValue(QString::fromStdString(r.source));
    q.addBindValue(r.tier ? QVariant(*r.tier) : QVariant());
    q.addBindValue(QString::fromStdString(r.table_label));
    q.addBindValue(r.time_s ? QVariant(*r.time_s) : QVariant());
    q.addBindValue(r.opt ? QVariant(*r.opt) : QVariant());
    q.addBindValue(r.trips);
    q.addBindValue(r.binned);
    q.addBindValue(r.failures);
    db_.exec(q, "test run");
    return q.lastInsertId().toLongLong();
  }

  // An action of `run` at row `row`; started_s null like a version-1 row when not given.
  void addAction(std::int64_t run, int row, const std::string& kind, double measured_s,
                 const std::string& outcome = "succeeded", const std::string& decided_by = "auto",
                 std::optional<double> started_s = std::nullopt) {
    QSqlQuery q = db_.query();
    q.prepare(
        "INSERT INTO actions (run_id, row, action_index, action, kind, reason, measured_s, outcome, decided_by,"
        " started_s) VALUES (?, ?, ?, ?, ?, 'test', ?, ?, ?, ?)");
    q.addBindValue(static_cast<qlonglong>(run));
    q.addBindValue(row);
    q.addBindValue(row);
    q.addBindValue(QString::fromStdString(kind + " of something"));
    q.addBindValue(QString::fromStdString(kind));
    q.addBindValue(measured_s);
    q.addBindValue(QString::fromStdString(outcome));
    q.addBindValue(QString::fromStdString(decided_by));
    q.addBindValue(started_s ? QVariant(*started_s) : QVariant());
    db_.exec(q, "test action");
  }

  void addEvent(std::int64_t run, int seq, const std::string& kind) {
    QSqlQuery q = db_.query();
    q.prepare(
        "INSERT INTO events (run_id, seq, at, run_s, kind, text) VALUES (?, ?, '2024-05-01T10:00:01Z', 1.0, ?, 'x')");
    q.addBindValue(static_cast<qlonglong>(run));
    q.addBindValue(seq);
    q.addBindValue(QString::fromStdString(kind));
    db_.exec(q, "test event");
  }

  void addFrame(std::int64_t run, int seq, const std::string& folder) {
    QSqlQuery q = db_.query();
    q.prepare(
        "INSERT INTO frames (run_id, seq, captured_at, folder, camera, detections, perceived, bytes)"
        " VALUES (?, ?, '2024-05-01T10:00:01Z', ?, '{}', '{}', '{}', 0)");
    q.addBindValue(static_cast<qlonglong>(run));
    q.addBindValue(seq);
    q.addBindValue(QString::fromStdString(folder));
    db_.exec(q, "test frame");
  }

  int count(const std::string& sql) const {
    QSqlQuery q = db_.query();
    if (!q.exec(QString::fromStdString(sql)) || !q.next()) return -1;
    return q.value(0).toInt();
  }

  RunDatabase& database() { return db_; }

 private:
  RunDatabase db_;
};

}  // namespace busboy::test
