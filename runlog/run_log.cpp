#include "run_log.h"

#include <atomic>

#include <QDateTime>
#include <QDir>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QVariant>

#include "model/scene_file.h"
#include "planning/action.h"

namespace busboy {
namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }
std::string text(const QVariant& v) { return v.toString().toStdString(); }

QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs); }

QSqlDatabase database(const std::string& connection) { return QSqlDatabase::database(text(connection), false); }

constexpr const char* kSchema[] = {
    "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS runs ("
    " id INTEGER PRIMARY KEY AUTOINCREMENT,"
    " started_at TEXT NOT NULL, ended_at TEXT,"
    " status TEXT NOT NULL CHECK (status IN ('running', 'done', 'aborted', 'faulted', 'interrupted')),"
    " policy TEXT NOT NULL, parameters TEXT NOT NULL, mode TEXT NOT NULL, seed TEXT NOT NULL,"
    " scene TEXT NOT NULL, cell TEXT NOT NULL,"
    " time_s REAL, actions INTEGER, trips INTEGER, binned INTEGER, dropped INTEGER,"
    " left_on_table INTEGER, failures INTEGER, opt REAL, cleared INTEGER, fault TEXT)",
    "CREATE TABLE IF NOT EXISTS actions ("
    " run_id INTEGER NOT NULL REFERENCES runs(id), row INTEGER NOT NULL, action_index INTEGER NOT NULL,"
    " action TEXT NOT NULL, kind TEXT NOT NULL, reason TEXT NOT NULL, predicted_s REAL,"
    " measured_s REAL NOT NULL, outcome TEXT NOT NULL,"
    " decided_by TEXT NOT NULL CHECK (decided_by IN ('auto', 'stepped', 'approved', 'skipped')),"
    " PRIMARY KEY (run_id, row))",
};

}  // namespace

std::filesystem::path RunLog::defaultPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return std::filesystem::path(dir.toStdString()) / "runs.sqlite";
}

RunLog::RunLog(const std::filesystem::path& path) : path_(path) {
  static std::atomic<int> opened{0};
  connection_ = "busboy-run-log-" + std::to_string(++opened);
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", text(connection_));
  db.setDatabaseName(text(path_.string()));
  if (!db.open()) {
    const std::string why = db.lastError().text().toStdString();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(text(connection_));
    throw RunLogError(path_.string() + ": cannot open the run log: " + why);
  }
  try {
    // WAL: every action's commit is durable without blocking readers (the history view).
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA foreign_keys=ON");
    for (const char* sql : kSchema) exec(sql);
    QSqlQuery version(database(connection_));
    version.exec("SELECT value FROM meta WHERE key = 'schema_version'");
    if (!version.next()) {
      QSqlQuery set(database(connection_));
      set.prepare("INSERT INTO meta (key, value) VALUES ('schema_version', ?)");
      set.addBindValue(kRunLogSchemaVersion);
      if (!set.exec()) throw RunLogError(path_.string() + ": " + set.lastError().text().toStdString());
    } else if (version.value(0).toInt() != kRunLogSchemaVersion) {
      throw RunLogError(path_.string() + ": the run log has schema version " + text(version.value(0)) +
                        ", this busboy reads version " + std::to_string(kRunLogSchemaVersion));
    }
    QSqlQuery interrupted(database(connection_));
    interrupted.prepare("UPDATE runs SET status = 'interrupted', ended_at = ? WHERE status = 'running'");
    interrupted.addBindValue(nowUtc());
    if (!interrupted.exec()) throw RunLogError(path_.string() + ": " + interrupted.lastError().text().toStdString());
    interrupted_ = interrupted.numRowsAffected();
  } catch (...) {
    db.close();
    db = QSqlDatabase();  // no handle may outlive the connection
    QSqlDatabase::removeDatabase(text(connection_));
    throw;
  }
}

RunLog::~RunLog() {
  {
    QSqlDatabase db = database(connection_);
    db.close();
  }
  QSqlDatabase::removeDatabase(text(connection_));
}

void RunLog::exec(const char* sql) const {
  QSqlQuery q(database(connection_));
  if (!q.exec(sql)) throw RunLogError(path_.string() + ": " + q.lastError().text().toStdString() + " (" + sql + ")");
}

std::int64_t RunLog::beginRun(const RunStart& start) {
  QSqlQuery q(database(connection_));
  q.prepare(
      "INSERT INTO runs (started_at, status, policy, parameters, mode, seed, scene, cell)"
      " VALUES (?, 'running', ?, ?, ?, ?, ?, ?)");
  q.addBindValue(nowUtc());
  q.addBindValue(text(start.policy));
  q.addBindValue(text(start.parameters.dump()));
  q.addBindValue(text(std::string(toString(start.mode))));
  q.addBindValue(text(std::to_string(start.seed)));
  q.addBindValue(text(serializeScene(start.scene)));
  q.addBindValue(text(start.cell));
  if (!q.exec()) throw RunLogError(path_.string() + ": cannot log the run: " + q.lastError().text().toStdString());
  return q.lastInsertId().toLongLong();
}

int RunLog::nextRow(std::int64_t run) const {
  QSqlQuery q(database(connection_));
  q.prepare("SELECT COALESCE(MAX(row), -1) + 1 FROM actions WHERE run_id = ?");
  q.addBindValue(static_cast<qlonglong>(run));
  if (!q.exec() || !q.next()) throw RunLogError(path_.string() + ": " + q.lastError().text().toStdString());
  return q.value(0).toInt();
}

namespace {

void bindAction(QSqlQuery& q, std::int64_t run, int row, int index, const Decision& d, std::optional<double> predicted,
                double measured, const std::string& outcome, DecidedBy how) {
  q.prepare(
      "INSERT INTO actions (run_id, row, action_index, action, kind, reason, predicted_s, measured_s, outcome,"
      " decided_by) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(row);
  q.addBindValue(index);
  q.addBindValue(QString::fromStdString(describe(d.action)));
  q.addBindValue(QString::fromStdString(std::string(actionName(d.action))));
  q.addBindValue(QString::fromStdString(d.reason));
  q.addBindValue(predicted ? QVariant(*predicted) : QVariant());
  q.addBindValue(measured);
  q.addBindValue(QString::fromStdString(outcome));
  q.addBindValue(QString::fromStdString(std::string(toString(how))));
}

}  // namespace

void RunLog::recordAction(std::int64_t run, const ActionRecord& record) {
  QSqlQuery q(database(connection_));
  std::string outcome(toString(record.execution.status));
  if (record.execution.empty_grasp) outcome = "empty grasp";
  bindAction(q, run, nextRow(run), record.index, record.decision, record.predicted_s, record.measured_s, outcome,
             record.how);
  if (!q.exec()) throw RunLogError(path_.string() + ": cannot log the action: " + q.lastError().text().toStdString());
}

void RunLog::recordSkip(std::int64_t run, const SkippedAction& skipped) {
  QSqlQuery q(database(connection_));
  bindAction(q, run, nextRow(run), skipped.index, skipped.decision, std::nullopt, 0.0, "skipped", DecidedBy::Skipped);
  if (!q.exec()) throw RunLogError(path_.string() + ": cannot log the skip: " + q.lastError().text().toStdString());
}

void RunLog::endRun(std::int64_t run, RunState final_state, const RunMetrics& m) {
  const char* status = m.fault ? "faulted" : final_state == RunState::Done ? "done" : "aborted";
  QSqlQuery q(database(connection_));
  q.prepare(
      "UPDATE runs SET ended_at = ?, status = ?, time_s = ?, actions = ?, trips = ?, binned = ?, dropped = ?,"
      " left_on_table = ?, failures = ?, opt = ?, cleared = ?, fault = ? WHERE id = ?");
  q.addBindValue(nowUtc());
  q.addBindValue(QString(status));
  q.addBindValue(m.time_s);
  q.addBindValue(m.actions);
  q.addBindValue(m.trips);
  q.addBindValue(m.binned);
  q.addBindValue(m.dropped);
  q.addBindValue(m.left_on_table);
  q.addBindValue(m.failures);
  q.addBindValue(m.opt);
  q.addBindValue(m.cleared ? 1 : 0);
  q.addBindValue(m.fault ? QVariant(text(*m.fault)) : QVariant());
  q.addBindValue(static_cast<qlonglong>(run));
  if (!q.exec()) throw RunLogError(path_.string() + ": cannot end the run: " + q.lastError().text().toStdString());
  if (q.numRowsAffected() != 1) throw RunLogError(path_.string() + ": no run " + std::to_string(run) + " to end");
}

std::vector<LoggedRun> RunLog::runs() const {
  QSqlQuery q(database(connection_));
  if (!q.exec("SELECT id, started_at, ended_at, status, policy, parameters, mode, seed, scene, cell, time_s, actions,"
              " trips, binned, dropped, left_on_table, failures, opt, cleared, fault FROM runs ORDER BY id DESC")) {
    throw RunLogError(path_.string() + ": " + q.lastError().text().toStdString());
  }
  std::vector<LoggedRun> out;
  while (q.next()) {
    LoggedRun r;
    r.id = q.value(0).toLongLong();
    r.started_at = text(q.value(1));
    r.ended_at = text(q.value(2));
    r.status = text(q.value(3));
    r.policy = text(q.value(4));
    r.parameters = nlohmann::json::parse(text(q.value(5)), nullptr, false);
    r.mode = text(q.value(6));
    r.seed = std::stoull(text(q.value(7)));
    r.scene = text(q.value(8));
    r.cell = text(q.value(9));
    r.time_s = q.value(10).toDouble();
    r.actions = q.value(11).toInt();
    r.trips = q.value(12).toInt();
    r.binned = q.value(13).toInt();
    r.dropped = q.value(14).toInt();
    r.left_on_table = q.value(15).toInt();
    r.failures = q.value(16).toInt();
    r.opt = q.value(17).toDouble();
    r.cleared = q.value(18).toInt() != 0;
    r.fault = text(q.value(19));
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<LoggedAction> RunLog::actions(std::int64_t run) const {
  QSqlQuery q(database(connection_));
  q.prepare(
      "SELECT row, action_index, action, kind, reason, predicted_s, measured_s, outcome, decided_by FROM actions"
      " WHERE run_id = ? ORDER BY row");
  q.addBindValue(static_cast<qlonglong>(run));
  if (!q.exec()) throw RunLogError(path_.string() + ": " + q.lastError().text().toStdString());
  std::vector<LoggedAction> out;
  while (q.next()) {
    LoggedAction a;
    a.row = q.value(0).toInt();
    a.index = q.value(1).toInt();
    a.action = text(q.value(2));
    a.kind = text(q.value(3));
    a.reason = text(q.value(4));
    if (!q.value(5).isNull()) a.predicted_s = q.value(5).toDouble();
    a.measured_s = q.value(6).toDouble();
    a.outcome = text(q.value(7));
    a.decided_by = text(q.value(8));
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace busboy
