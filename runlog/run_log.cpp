#include "run_log.h"

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QVariant>

#include "model/scene_file.h"
#include "planning/action.h"
#include "planning/action_json.h"
#include "qt_text.h"
#include "session_lock.h"

namespace busboy {
namespace {

using runlog_detail::qtText;
QVariant orNull(const std::optional<int>& v) { return v ? QVariant(*v) : QVariant(); }
QVariant orNull(const std::optional<double>& v) { return v ? QVariant(*v) : QVariant(); }
std::optional<int> optionalInt(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<int>(v.toInt());
}
nlohmann::json jsonOf(const QVariant& v) {
  return v.isNull() ? nlohmann::json(nullptr) : nlohmann::json::parse(qtText(v), nullptr, false);
}

QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs); }

const char* const kRunColumns =
    "id, started_at, ended_at, status, policy, parameters, mode, seed, scene, cell, time_s, actions, trips, binned,"
    " dropped, left_on_table, failures, opt, cleared, fault, simulated, source, tier, scene_index, table_label, batch,"
    " elapsed_s";

LoggedRun runOf(const QSqlQuery& q, const RunDatabase& db) {
  LoggedRun r;
  r.id = q.value(0).toLongLong();
  r.started_at = qtText(q.value(1));
  r.ended_at = qtText(q.value(2));
  r.status = qtText(q.value(3));
  r.policy = qtText(q.value(4));
  r.parameters = jsonOf(q.value(5));
  r.mode = qtText(q.value(6));
  bool seed_ok = false;
  r.seed = q.value(7).toString().toULongLong(&seed_ok);  // stored as text: all 64 bits
  if (!seed_ok) {
    throw RunLogError(db.path().string() + ": run " + std::to_string(r.id) + ": seed '" +
                      qtText(q.value(7)) +
                      "' is not a whole number from 0 to 18446744073709551615");
  }
  r.scene = qtText(q.value(8));
  r.cell = qtText(q.value(9));
  r.time_s = q.value(10).toDouble();
  r.actions = q.value(11).toInt();
  r.trips = q.value(12).toInt();
  r.binned = q.value(13).toInt();
  r.dropped = q.value(14).toInt();
  r.left_on_table = q.value(15).toInt();
  r.failures = q.value(16).toInt();
  r.opt = q.value(17).toDouble();
  r.cleared = q.value(18).toInt() != 0;
  r.fault = qtText(q.value(19));
  r.simulated = q.value(20).toInt() != 0;
  r.source = qtText(q.value(21));
  r.tier = optionalInt(q.value(22));
  r.scene_index = optionalInt(q.value(23));
  r.table_label = qtText(q.value(24));
  r.batch = jsonOf(q.value(25));
  r.elapsed_s = q.value(26).toDouble();
  return r;
}

nlohmann::json jointsJson(const JointVector& q) {
  return nlohmann::json(std::vector<double>(q.begin(), q.end()));
}

std::optional<JointVector> jointsOf(const QVariant& v) {
  const nlohmann::json j = jsonOf(v);
  if (!j.is_array() || j.size() != kArmJoints) return std::nullopt;
  JointVector q{};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    if (!j[i].is_number()) return std::nullopt;
    q[i] = j[i].get<double>();
  }
  return q;
}

}  // namespace

std::string_view toString(RunSource source) { return source == RunSource::Live ? "live" : "batch"; }

std::string_view toString(RunEventKind kind) {
  switch (kind) {
    case RunEventKind::Fault: return "fault";
    case RunEventKind::Pause: return "pause";
    case RunEventKind::Resume: return "resume";
    case RunEventKind::Acknowledge: return "acknowledge";
    case RunEventKind::Skip: return "skip";
    case RunEventKind::Abort: return "abort";
  }
  return "?";
}

std::filesystem::path frameRoot(const std::filesystem::path& database) {
  std::filesystem::path root = database;
  root.replace_extension(".frames");
  return root;
}

std::filesystem::path RunLog::defaultPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return std::filesystem::path(dir.toStdString()) / "runs.sqlite";
}

RunLog::RunLog(const std::filesystem::path& path)
    : db_(std::make_unique<RunDatabase>(path)), session_(std::make_unique<SessionLock>(path)) {
  // Runs whose writer is gone: interrupted, with every action that had ended kept.
  QSqlQuery running = db_->query();
  running.prepare("SELECT id, session FROM runs WHERE status = 'running'");
  db_->exec(running, "cannot read the running runs");
  std::vector<std::pair<qlonglong, std::string>> gone;
  while (running.next()) {
    const std::string session = qtText(running.value(1));
    if (SessionLock::isGone(path, session))
      gone.emplace_back(running.value(0).toLongLong(), session);
  }
  for (const auto& [id, session] : gone) {
    QSqlQuery mark = db_->query();
    mark.prepare(
        "UPDATE runs SET status = 'interrupted', ended_at = ? WHERE id = ? AND status = 'running'");
    mark.addBindValue(nowUtc());
    mark.addBindValue(id);
    db_->exec(mark, "cannot mark run " + std::to_string(id) + " interrupted");
    interrupted_ += mark.numRowsAffected();
    SessionLock::forget(path, session);
  }
}

RunLog::~RunLog() = default;

RunLog::Transaction::Transaction(RunLog& log) : log_(log) {
  QSqlDatabase db = QSqlDatabase::database(qtText(log_.db_->connection()), false);
  if (!db.transaction())
    throw RunLogError(log_.path().string() +
                      ": cannot begin: " + db.lastError().text().toStdString());
}

RunLog::Transaction::~Transaction() {
  if (!done_) QSqlDatabase::database(qtText(log_.db_->connection()), false).rollback();
}

void RunLog::Transaction::commit() {
  QSqlDatabase db = QSqlDatabase::database(qtText(log_.db_->connection()), false);
  if (!db.commit())
    throw RunLogError(log_.path().string() +
                      ": cannot commit: " + db.lastError().text().toStdString());
  done_ = true;
}

std::int64_t RunLog::beginRun(const RunStart& start) {
  QSqlQuery q = db_->query();
  q.prepare(
      "INSERT INTO runs (started_at, status, policy, parameters, mode, seed, scene, cell, simulated, source, tier,"
      " scene_index, table_label, batch, session) VALUES (?, 'running', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(nowUtc());
  q.addBindValue(qtText(start.policy));
  q.addBindValue(qtText(start.parameters.dump()));
  q.addBindValue(qtText(std::string(toString(start.mode))));
  q.addBindValue(qtText(std::to_string(start.seed)));
  q.addBindValue(qtText(serializeScene(start.scene)));
  q.addBindValue(qtText(start.cell));
  q.addBindValue(start.simulated ? 1 : 0);
  q.addBindValue(qtText(std::string(toString(start.source))));
  q.addBindValue(orNull(start.tier));
  q.addBindValue(orNull(start.scene_index));
  q.addBindValue(qtText(start.table_label));
  q.addBindValue(start.batch.is_null() ? QVariant() : QVariant(qtText(start.batch.dump())));
  q.addBindValue(qtText(session_->id()));
  db_->exec(q, "cannot log the run");
  return q.lastInsertId().toLongLong();
}

int RunLog::nextRow(std::int64_t run) const {
  QSqlQuery q = db_->query();
  q.prepare("SELECT COALESCE(MAX(row), -1) + 1 FROM actions WHERE run_id = ?");
  q.addBindValue(static_cast<qlonglong>(run));
  db_->exec(q, "cannot number the action");
  if (!q.next()) throw RunLogError(path().string() + ": cannot number the action");
  return q.value(0).toInt();
}

namespace {

struct ActionRow {
  int index = 0;
  const Decision* decision = nullptr;
  std::optional<double> predicted;
  double measured = 0.0;
  std::string outcome;
  DecidedBy how = DecidedBy::Auto;
  std::optional<int> frame;
  std::optional<JointVector> arm_q;
  std::optional<double> started_s;
  std::vector<std::string> effects;
};

void bindAction(QSqlQuery& q, std::int64_t run, int row, const ActionRow& a) {
  q.prepare(
      "INSERT INTO actions (run_id, row, action_index, action, kind, reason, predicted_s, measured_s, outcome,"
      " decided_by, action_json, frame, arm_q, started_s, effects) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(row);
  q.addBindValue(a.index);
  q.addBindValue(qtText(describe(a.decision->action)));
  q.addBindValue(qtText(std::string(actionName(a.decision->action))));
  q.addBindValue(qtText(a.decision->reason));
  q.addBindValue(orNull(a.predicted));
  q.addBindValue(a.measured);
  q.addBindValue(qtText(a.outcome));
  q.addBindValue(qtText(std::string(toString(a.how))));
  q.addBindValue(qtText(actionToJson(a.decision->action).dump()));
  q.addBindValue(orNull(a.frame));
  q.addBindValue(a.arm_q ? QVariant(qtText(jointsJson(*a.arm_q).dump())) : QVariant());
  q.addBindValue(orNull(a.started_s));
  q.addBindValue(qtText(nlohmann::json(a.effects).dump()));
}

std::vector<std::string> effectsOf(const ActionEffects& e) {
  std::vector<std::string> out;
  for (const std::string& id : e.binned) out.push_back(id + " binned");
  for (const std::string& id : e.dropped) out.push_back(id + " dropped");
  out.insert(out.end(), e.events.begin(), e.events.end());
  return out;
}

}  // namespace

void RunLog::recordAction(std::int64_t run, const ActionRecord& record,
                          const std::optional<int>& frame, const std::optional<JointVector>& arm_q,
                          const std::optional<double>& started_s) {
  ActionRow a;
  a.index = record.index;
  a.decision = &record.decision;
  a.predicted = record.predicted_s;
  a.measured = record.measured_s;
  a.outcome =
      record.execution.empty_grasp ? "empty grasp" : std::string(toString(record.execution.status));
  a.how = record.how;
  a.frame = frame;
  a.arm_q = arm_q;
  a.started_s = started_s;
  a.effects = effectsOf(record.effects);
  QSqlQuery q = db_->query();
  bindAction(q, run, nextRow(run), a);
  db_->exec(q, "cannot log the action");
}

void RunLog::recordSkip(std::int64_t run, const SkippedAction& skipped,
                        const std::optional<int>& frame) {
  ActionRow a;
  a.index = skipped.index;
  a.decision = &skipped.decision;
  a.outcome = "skipped";
  a.how = DecidedBy::Skipped;
  a.frame = frame;
  QSqlQuery q = db_->query();
  bindAction(q, run, nextRow(run), a);
  db_->exec(q, "cannot log the skip");
}

void RunLog::recordEvent(std::int64_t run, RunEventKind kind, double run_s,
                         const std::string& what) {
  QSqlQuery q = db_->query();
  q.prepare(
      "INSERT INTO events (run_id, seq, at, run_s, kind, text) VALUES (?, (SELECT COALESCE(MAX(seq), -1) + 1 FROM"
      " events WHERE run_id = ?), ?, ?, ?, ?)");
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(nowUtc());
  q.addBindValue(run_s);
  q.addBindValue(qtText(std::string(toString(kind))));
  q.addBindValue(qtText(what));
  db_->exec(q, "cannot log the event");
}

void RunLog::recordFrame(std::int64_t run, const LoggedFrame& f) {
  QSqlQuery q = db_->query();
  q.prepare(
      "INSERT INTO frames (run_id, seq, captured_at, folder, camera, detections, perceived, bytes)"
      " VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(f.seq);
  q.addBindValue(f.captured_at.empty() ? nowUtc() : qtText(f.captured_at));
  q.addBindValue(qtText(f.folder));
  q.addBindValue(qtText(f.camera.dump()));
  q.addBindValue(qtText(f.detections));
  q.addBindValue(qtText(f.perceived));
  q.addBindValue(static_cast<qlonglong>(f.bytes));
  db_->exec(q, "cannot log the frame");
}

void RunLog::setFrameBytes(std::int64_t run, int seq, std::int64_t bytes) {
  QSqlQuery q = db_->query();
  q.prepare("UPDATE frames SET bytes = ? WHERE run_id = ? AND seq = ?");
  q.addBindValue(static_cast<qlonglong>(bytes));
  q.addBindValue(static_cast<qlonglong>(run));
  q.addBindValue(seq);
  db_->exec(q, "cannot note the frame's size");
}

void RunLog::endRun(std::int64_t run, RunState final_state, const RunMetrics& m) {
  const char* status = m.fault ? "faulted" : final_state == RunState::Done ? "done" : "aborted";
  QSqlQuery q = db_->query();
  q.prepare(
      "UPDATE runs SET ended_at = ?, status = ?, time_s = ?, actions = ?, trips = ?, binned = ?, dropped = ?,"
      " left_on_table = ?, failures = ?, opt = ?, cleared = ?, fault = ?, elapsed_s = ? WHERE id = ?");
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
  q.addBindValue(m.fault ? QVariant(qtText(*m.fault)) : QVariant());
  q.addBindValue(m.elapsed_s);
  q.addBindValue(static_cast<qlonglong>(run));
  db_->exec(q, "cannot end the run");
  if (q.numRowsAffected() != 1)
    throw RunLogError(path().string() + ": no run " + std::to_string(run) + " to end");
}

std::vector<LoggedRun> readRuns(const RunDatabase& db) {
  QSqlQuery q = db.query();
  q.prepare(QString("SELECT %1 FROM runs ORDER BY id DESC").arg(kRunColumns));
  db.exec(q, "cannot read the runs");
  std::vector<LoggedRun> out;
  while (q.next()) out.push_back(runOf(q, db));
  return out;
}

std::optional<LoggedRun> readRun(const RunDatabase& db, std::int64_t id) {
  QSqlQuery q = db.query();
  q.prepare(QString("SELECT %1 FROM runs WHERE id = ?").arg(kRunColumns));
  q.addBindValue(static_cast<qlonglong>(id));
  db.exec(q, "cannot read run " + std::to_string(id));
  if (!q.next()) return std::nullopt;
  return runOf(q, db);
}

std::vector<LoggedAction> readActions(const RunDatabase& db, std::int64_t run) {
  QSqlQuery q = db.query();
  q.prepare(
      "SELECT row, action_index, action, kind, reason, predicted_s, measured_s, outcome, decided_by, action_json,"
      " frame, arm_q, started_s, effects FROM actions WHERE run_id = ? ORDER BY row");
  q.addBindValue(static_cast<qlonglong>(run));
  db.exec(q, "cannot read the actions");
  std::vector<LoggedAction> out;
  while (q.next()) {
    LoggedAction a;
    a.row = q.value(0).toInt();
    a.index = q.value(1).toInt();
    a.action = qtText(q.value(2));
    a.kind = qtText(q.value(3));
    a.reason = qtText(q.value(4));
    if (!q.value(5).isNull()) a.predicted_s = q.value(5).toDouble();
    a.measured_s = q.value(6).toDouble();
    a.outcome = qtText(q.value(7));
    a.decided_by = qtText(q.value(8));
    a.action_json = jsonOf(q.value(9));
    a.frame = optionalInt(q.value(10));
    a.arm_q = jointsOf(q.value(11));
    if (!q.value(12).isNull()) a.started_s = q.value(12).toDouble();
    const nlohmann::json effects = jsonOf(q.value(13));
    if (effects.is_array()) {
      for (const nlohmann::json& e : effects) {
        if (e.is_string()) a.effects.push_back(e.get<std::string>());
      }
    }
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<LoggedEvent> readEvents(const RunDatabase& db, std::int64_t run) {
  QSqlQuery q = db.query();
  q.prepare("SELECT seq, at, run_s, kind, text FROM events WHERE run_id = ? ORDER BY seq");
  q.addBindValue(static_cast<qlonglong>(run));
  db.exec(q, "cannot read the events");
  std::vector<LoggedEvent> out;
  while (q.next()) {
    out.push_back(LoggedEvent{q.value(0).toInt(), qtText(q.value(1)), q.value(2).toDouble(),
                              qtText(q.value(3)), qtText(q.value(4))});
  }
  return out;
}

std::vector<LoggedFrame> readFrames(const RunDatabase& db, std::int64_t run) {
  QSqlQuery q = db.query();
  q.prepare(
      "SELECT seq, captured_at, folder, camera, detections, perceived, bytes FROM frames WHERE run_id = ? ORDER BY seq");
  q.addBindValue(static_cast<qlonglong>(run));
  db.exec(q, "cannot read the frames");
  std::vector<LoggedFrame> out;
  while (q.next()) {
    LoggedFrame f;
    f.seq = q.value(0).toInt();
    f.captured_at = qtText(q.value(1));
    f.folder = qtText(q.value(2));
    f.camera = jsonOf(q.value(3));
    f.detections = qtText(q.value(4));
    f.perceived = qtText(q.value(5));
    f.bytes = q.value(6).toLongLong();
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<LoggedRun> RunLog::runs() const { return readRuns(*db_); }
std::optional<LoggedRun> RunLog::run(std::int64_t id) const { return readRun(*db_, id); }
std::vector<LoggedAction> RunLog::actions(std::int64_t run) const { return readActions(*db_, run); }
std::vector<LoggedEvent> RunLog::events(std::int64_t run) const { return readEvents(*db_, run); }
std::vector<LoggedFrame> RunLog::frames(std::int64_t run) const { return readFrames(*db_, run); }

}  // namespace busboy
