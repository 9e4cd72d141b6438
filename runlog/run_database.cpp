#include "run_database.h"

#include <atomic>
#include <functional>
#include <vector>

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include "qt_text.h"

namespace busboy {
namespace {

using runlog_detail::qtText;

// Version 1: runs and their actions.
const std::vector<std::string> kVersion1 = {
    "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE runs ("
    " id INTEGER PRIMARY KEY AUTOINCREMENT,"
    " started_at TEXT NOT NULL, ended_at TEXT,"
    " status TEXT NOT NULL CHECK (status IN ('running', 'done', 'aborted', 'faulted', 'interrupted')),"
    " policy TEXT NOT NULL, parameters TEXT NOT NULL, mode TEXT NOT NULL, seed TEXT NOT NULL,"
    " scene TEXT NOT NULL, cell TEXT NOT NULL,"
    " time_s REAL, actions INTEGER, trips INTEGER, binned INTEGER, dropped INTEGER,"
    " left_on_table INTEGER, failures INTEGER, opt REAL, cleared INTEGER, fault TEXT)",
    "CREATE TABLE actions ("
    " run_id INTEGER NOT NULL REFERENCES runs(id), row INTEGER NOT NULL, action_index INTEGER NOT NULL,"
    " action TEXT NOT NULL, kind TEXT NOT NULL, reason TEXT NOT NULL, predicted_s REAL,"
    " measured_s REAL NOT NULL, outcome TEXT NOT NULL,"
    " decided_by TEXT NOT NULL CHECK (decided_by IN ('auto', 'stepped', 'approved', 'skipped')),"
    " PRIMARY KEY (run_id, row))",
};

// Version 2: where a run came from (live or batch) and what it was, the frame of each decision,
// the events. Existing runs are live runs of a simulated cell (all version 1 could log).
const std::vector<std::string> kVersion2 = {
    "ALTER TABLE runs ADD COLUMN source TEXT NOT NULL DEFAULT 'live' CHECK (source IN ('live', 'batch'))",
    "ALTER TABLE runs ADD COLUMN simulated INTEGER NOT NULL DEFAULT 1",
    "ALTER TABLE runs ADD COLUMN tier INTEGER",
    "ALTER TABLE runs ADD COLUMN scene_index INTEGER",
    "ALTER TABLE runs ADD COLUMN table_label TEXT NOT NULL DEFAULT ''",
    "ALTER TABLE runs ADD COLUMN batch TEXT",
    "ALTER TABLE runs ADD COLUMN elapsed_s REAL",
    "ALTER TABLE runs ADD COLUMN session TEXT",
    "CREATE INDEX runs_started ON runs (started_at)",
    "ALTER TABLE actions ADD COLUMN action_json TEXT",
    "ALTER TABLE actions ADD COLUMN frame INTEGER",
    "ALTER TABLE actions ADD COLUMN arm_q TEXT",
    "ALTER TABLE actions ADD COLUMN started_s REAL",
    "ALTER TABLE actions ADD COLUMN effects TEXT",
    "CREATE TABLE frames ("
    " run_id INTEGER NOT NULL REFERENCES runs(id), seq INTEGER NOT NULL, captured_at TEXT NOT NULL,"
    " folder TEXT NOT NULL, camera TEXT NOT NULL, detections TEXT NOT NULL, perceived TEXT NOT NULL,"
    " bytes INTEGER NOT NULL DEFAULT 0,"
    " PRIMARY KEY (run_id, seq))",
    "CREATE TABLE events ("
    " run_id INTEGER NOT NULL REFERENCES runs(id), seq INTEGER NOT NULL, at TEXT NOT NULL,"
    " run_s REAL NOT NULL, kind TEXT NOT NULL, text TEXT NOT NULL, PRIMARY KEY (run_id, seq))",
};

// kMigrations[n] takes a file from version n to n + 1.
const std::vector<std::string>* const kMigrations[] = {&kVersion1, &kVersion2};
static_assert(std::size(kMigrations) == kRunLogSchemaVersion);

}  // namespace

RunDatabase::RunDatabase(const std::filesystem::path& path) : path_(path) {
  static std::atomic<int> opened{0};
  connection_ = "busboy-run-db-" + std::to_string(++opened);
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", qtText(connection_));
  db.setDatabaseName(qtText(path_.string()));
  // Another process writing (a console and busboy-eval on one file) holds the lock briefly.
  db.setConnectOptions("QSQLITE_BUSY_TIMEOUT=5000");
  if (!db.open()) {
    const std::string why = db.lastError().text().toStdString();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(qtText(connection_));
    throw RunLogError(path_.string() + ": cannot open the run log: " + why);
  }
  try {
    // WAL: every action's commit is durable without blocking readers (the history view).
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA foreign_keys=ON");
    migrate();
  } catch (...) {
    db.close();
    db = QSqlDatabase();  // no handle may outlive the connection
    QSqlDatabase::removeDatabase(qtText(connection_));
    throw;
  }
}

RunDatabase::~RunDatabase() {
  {
    QSqlDatabase db = QSqlDatabase::database(qtText(connection_), false);
    db.close();
  }
  QSqlDatabase::removeDatabase(qtText(connection_));
}

QSqlQuery RunDatabase::query() const {
  return QSqlQuery(QSqlDatabase::database(qtText(connection_), false));
}

void RunDatabase::exec(const std::string& sql) const {
  QSqlQuery q = query();
  if (!q.exec(qtText(sql))) {
    throw RunLogError(path_.string() + ": " + q.lastError().text().toStdString() + " (" + sql +
                      ")");
  }
}

void RunDatabase::exec(QSqlQuery& q, const std::string& what) const {
  if (!q.exec())
    throw RunLogError(path_.string() + ": " + what + ": " + q.lastError().text().toStdString());
}

int RunDatabase::storedVersion() const {
  QSqlQuery tables = query();
  if (!tables.exec("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'") ||
      !tables.next()) {
    throw RunLogError(path_.string() +
                      ": not a run log: " + tables.lastError().text().toStdString());
  }
  if (tables.value(0).toInt() == 0) return 0;
  QSqlQuery v = query();
  if (!v.exec("SELECT value FROM meta WHERE key = 'schema_version'") || !v.next()) {
    throw RunLogError(path_.string() + ": a meta table without a schema version: not a run log");
  }
  bool ok = false;
  const int version = v.value(0).toString().toInt(&ok);
  if (!ok || version < kOldestRunLogSchemaVersion) {
    throw RunLogError(path_.string() + ": the run log's schema version '" +
                      v.value(0).toString().toStdString() + "' is not one busboy ever wrote");
  }
  if (version > kRunLogSchemaVersion) {
    throw RunLogError(path_.string() + ": the run log has schema version " +
                      std::to_string(version) + ", newer than this busboy, which reads versions " +
                      std::to_string(kOldestRunLogSchemaVersion) + " to " +
                      std::to_string(kRunLogSchemaVersion));
  }
  return version;
}

void RunDatabase::migrate() {
  version_on_open_ = storedVersion();
  if (version_on_open_ == kRunLogSchemaVersion) return;
  // Two processes may open an old file at once: the write lock is taken first and the version
  // read again under it, so the second finds the file upgraded and does nothing.
  exec("BEGIN IMMEDIATE");
  try {
    const int version = storedVersion();
    for (int step = version; step < kRunLogSchemaVersion; ++step) {
      for (const std::string& sql : *kMigrations[step]) exec(sql);
      exec(step == 0 ? "INSERT INTO meta (key, value) VALUES ('schema_version', '1')"
                     : "UPDATE meta SET value = '" + std::to_string(step + 1) +
                           "' WHERE key = 'schema_version'");
    }
    exec("COMMIT");
  } catch (...) {
    QSqlQuery rollback = query();
    rollback.exec("ROLLBACK");
    throw;
  }
}

}  // namespace busboy
