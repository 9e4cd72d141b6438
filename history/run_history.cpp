#include "run_history.h"

#include <algorithm>
#include <system_error>
#include <unordered_map>

#include <QSqlQuery>
#include <QVariant>

#include "frame_store.h"
#include "run_database.h"
#include "run_log.h"

namespace busboy {
namespace {

std::string text(const QVariant& v) { return v.toString().toStdString(); }
std::optional<int> optionalInt(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<int>(v.toInt());
}
std::optional<double> optionalDouble(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
}

// The summary columns, in the order readSummary reads them.
constexpr const char* kSummaryColumns =
    "id, started_at, ended_at, status, policy, mode, seed, cell, simulated, source, tier, scene_index, table_label,"
    " time_s, opt, elapsed_s, actions, trips, binned, dropped, left_on_table, failures, cleared, fault";

RunSummary readSummary(const QSqlQuery& q) {
  RunSummary r;
  r.id = q.value(0).toLongLong();
  r.started_at = text(q.value(1));
  r.ended_at = text(q.value(2));
  r.started_ms = parseIsoUtcMs(r.started_at);
  if (r.started_ms) r.day = utcDay(*r.started_ms);
  r.status = text(q.value(3));
  r.policy = text(q.value(4));
  r.mode = text(q.value(5));
  r.seed = q.value(6).toString().toULongLong();  // stored as text: all 64 bits
  r.cell = text(q.value(7));
  r.simulated = q.value(8).isNull() || q.value(8).toInt() != 0;
  r.source = q.value(9).isNull() ? "live" : text(q.value(9));
  r.tier = optionalInt(q.value(10));
  r.scene_index = optionalInt(q.value(11));
  r.table_label = text(q.value(12));
  r.time_s = optionalDouble(q.value(13));
  r.opt = optionalDouble(q.value(14));
  r.elapsed_s = q.value(15).toDouble();
  r.actions = q.value(16).toInt();
  r.trips = q.value(17).toInt();
  r.binned = q.value(18).toInt();
  r.dropped = q.value(19).toInt();
  r.left_on_table = q.value(20).toInt();
  r.failures = q.value(21).toInt();
  r.cleared = q.value(22).toInt() != 0;
  r.fault = text(q.value(23));
  return r;
}

// Executed actions per primitive, skips, and all actions, per run: one pass in the order of the
// actions' primary key (run_id first), so grouping needs no sort (a GROUP BY run_id, kind would
// sort 200,000 rows for 10,000 runs).
std::string countsQuery() {
  std::string sql = "SELECT run_id";
  for (const Primitive p : kPrimitives) {
    sql += ", SUM(kind = '" + std::string(toString(p)) + "' AND decided_by <> 'skipped')";
  }
  return sql + ", SUM(decided_by = 'skipped'), COUNT(*) FROM actions GROUP BY run_id";
}

void addCount(ActionCounts& counts, const std::string& kind, bool skipped, int n) {
  if (skipped) {
    counts.skipped += n;
  } else if (const auto p = parsePrimitive(kind)) {
    counts[*p] += n;
  } else {
    counts.other += n;
  }
}

// Where a frame row's folder is on disk, when it lies inside the database's frame root (a row
// pointing elsewhere is never followed: deleting runs must not reach outside their frames).
std::optional<std::filesystem::path> frameFolder(const std::filesystem::path& database,
                                                 const std::string& folder) {
  if (folder.empty()) return std::nullopt;
  const std::filesystem::path root = frameRoot(database).lexically_normal();
  const std::filesystem::path full = FrameStore::locate(database, folder).lexically_normal();
  const auto [r, f] = std::mismatch(root.begin(), root.end(), full.begin(), full.end());
  if (r != root.end() || f == full.end()) return std::nullopt;
  return full;
}

}  // namespace

RunHistory::RunHistory(const std::filesystem::path& path)
    : db_(std::make_unique<RunDatabase>(path)) {}

RunHistory::~RunHistory() = default;

const std::filesystem::path& RunHistory::path() const { return db_->path(); }

std::vector<RunSummary> RunHistory::readRuns() const {
  QSqlQuery q = db_->query();
  q.setForwardOnly(true);  // no caching of rows already read: 10,000 rows stay fast
  q.prepare(QString("SELECT %1 FROM runs ORDER BY id DESC").arg(kSummaryColumns));
  db_->exec(q, "cannot read the runs");
  std::vector<RunSummary> runs;
  while (q.next()) runs.push_back(readSummary(q));

  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) index.emplace(runs[i].id, i);
  QSqlQuery counts = db_->query();
  counts.setForwardOnly(true);
  counts.prepare(QString::fromStdString(countsQuery()));
  db_->exec(counts, "cannot count the actions");
  while (counts.next()) {
    const auto it = index.find(counts.value(0).toLongLong());
    if (it == index.end()) continue;  // actions of a run written since the first query
    ActionCounts& c = runs[it->second].counts;
    int known = 0;
    for (std::size_t p = 0; p < kPrimitiveCount; ++p) {
      c.executed[p] = counts.value(static_cast<int>(p) + 1).toInt();
      known += c.executed[p];
    }
    c.skipped = counts.value(kPrimitiveCount + 1).toInt();
    c.other = counts.value(kPrimitiveCount + 2).toInt() - c.skipped - known;
  }
  return runs;
}

std::vector<TimelineAction> RunHistory::readTimeline(std::int64_t run) const {
  QSqlQuery q = db_->query();
  q.setForwardOnly(true);
  q.prepare(
      "SELECT row, kind, action, started_s, measured_s, outcome, decided_by FROM actions WHERE run_id = ? ORDER BY row");
  q.addBindValue(static_cast<qlonglong>(run));
  db_->exec(q, "cannot read the actions of run " + std::to_string(run));
  std::vector<TimelineAction> out;
  double clock = 0.0;  // a version-1 row has no start: the measured time before it is its start
  while (q.next()) {
    TimelineAction a;
    a.row = q.value(0).toInt();
    a.kind = text(q.value(1));
    a.action = text(q.value(2));
    a.measured_s = q.value(4).toDouble();
    a.started_s = q.value(3).isNull() ? clock : q.value(3).toDouble();
    a.outcome = text(q.value(5));
    a.decided_by = text(q.value(6));
    clock = a.started_s + a.measured_s;
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<RunDetails> RunHistory::readDetails(const std::vector<std::int64_t>& ids) const {
  std::vector<RunDetails> out;
  for (const std::int64_t id : ids) {
    QSqlQuery q = db_->query();
    q.setForwardOnly(true);
    q.prepare(QString("SELECT %1, parameters FROM runs WHERE id = ?").arg(kSummaryColumns));
    q.addBindValue(static_cast<qlonglong>(id));
    db_->exec(q, "cannot read run " + std::to_string(id));
    if (!q.next()) throw RunLogError(path().string() + ": there is no run " + std::to_string(id));
    RunDetails d;
    d.summary = readSummary(q);
    d.parameters = nlohmann::json::parse(text(q.value(24)), nullptr, false);
    if (d.parameters.is_discarded()) d.parameters = nullptr;
    d.timeline = readTimeline(id);
    for (const TimelineAction& a : d.timeline)
      addCount(d.summary.counts, a.kind, a.decided_by == "skipped", 1);
    out.push_back(std::move(d));
  }
  return out;
}

DeletedRuns RunHistory::deleteRuns(const std::vector<std::int64_t>& ids) {
  DeletedRuns deleted;
  std::vector<std::filesystem::path> folders;
  std::vector<std::int64_t> removed_runs;
  // BEGIN IMMEDIATE: the write lock now, so the status read below stays true until the commit.
  db_->exec("BEGIN IMMEDIATE");
  try {
    for (const std::int64_t id : ids) {
      QSqlQuery status = db_->query();
      status.prepare("SELECT status FROM runs WHERE id = ?");
      status.addBindValue(static_cast<qlonglong>(id));
      db_->exec(status, "cannot read run " + std::to_string(id));
      if (!status.next()) continue;
      if (text(status.value(0)) == "running") {
        throw RunLogError(path().string() + ": run " + std::to_string(id) +
                          " is still running; it can be deleted once it has ended");
      }
      QSqlQuery frames = db_->query();
      frames.prepare("SELECT folder FROM frames WHERE run_id = ?");
      frames.addBindValue(static_cast<qlonglong>(id));
      db_->exec(frames, "cannot read the frames of run " + std::to_string(id));
      while (frames.next()) {
        if (auto folder = frameFolder(path(), text(frames.value(0))))
          folders.push_back(std::move(*folder));
      }
      const auto remove = [&](const char* table, const char* key) {
        QSqlQuery q = db_->query();
        q.prepare(QString("DELETE FROM %1 WHERE %2 = ?").arg(table, key));
        q.addBindValue(static_cast<qlonglong>(id));
        db_->exec(q, std::string("cannot delete the ") + table + " of run " + std::to_string(id));
        return q.numRowsAffected();
      };
      deleted.frames += remove("frames", "run_id");
      deleted.events += remove("events", "run_id");
      deleted.actions += remove("actions", "run_id");
      deleted.runs += remove("runs", "id");
      removed_runs.push_back(id);
    }
    db_->exec("COMMIT");
  } catch (...) {
    try {
      db_->exec("ROLLBACK");
    } catch (const RunLogError&) {
      // The first error is the one to report.
    }
    throw;
  }
  // The rows are gone first: a folder that cannot be removed leaves files, never a row that
  // points at nothing.
  for (const std::filesystem::path& folder : folders) {
    std::error_code ec;
    const auto removed = std::filesystem::remove_all(folder, ec);
    if (ec) {
      deleted.problems.push_back(folder.string() + ": " + ec.message());
    } else if (removed > 0) {
      ++deleted.folders;
    }
  }
  // What is left of each run's frame folder: half-written frames, frames without a row.
  for (const std::int64_t id : removed_runs) FrameStore::removeRun(path(), id);
  return deleted;
}

}  // namespace busboy
