// The run log: every clearing run, its actions and how it ended, in one SQLite database through
// QtSql, so the history survives the console. Each action is committed when it ends (WAL mode),
// so a crash loses at most the action in progress; a run still marked running when the log is
// opened again was interrupted and is marked so. The schema carries its version, and a database
// of another version is refused rather than misread.
//
// Threading: a RunLog is used from the thread that made it (a QtSql connection belongs to one
// thread); the console's engine makes it on its worker thread and writes each action as it ends,
// so a slow disk never stalls the window.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/table_state.h"
#include "run/run_metrics.h"
#include "run/run_state.h"

namespace busboy {

class RunLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kRunLogSchemaVersion = 1;

// What is known of a run when it starts.
struct RunStart {
  std::string policy;
  nlohmann::json parameters = nlohmann::json::object();  // the policy's: bin delay, drop penalty, ...
  RunMode mode = RunMode::Auto;
  std::uint64_t seed = 0;
  TableState scene{TableSize{}};
  std::string cell;  // which cell ran it
};

// A run as the log holds it.
struct LoggedRun {
  std::int64_t id = 0;
  std::string started_at;  // ISO 8601, UTC
  std::string ended_at;    // empty while running
  std::string status;      // running, done, aborted, faulted, interrupted
  std::string policy;
  nlohmann::json parameters;
  std::string mode;
  std::uint64_t seed = 0;
  std::string scene;  // the scene file
  std::string cell;
  double time_s = 0.0;
  int actions = 0;
  int trips = 0;
  int binned = 0;
  int dropped = 0;
  int left_on_table = 0;
  int failures = 0;
  double opt = 0.0;
  bool cleared = false;
  std::string fault;
};

struct LoggedAction {
  int row = 0;          // order within the run, skips included
  int index = 0;        // the action index it was offered at
  std::string action;   // describe(action)
  std::string kind;     // actionName(action)
  std::string reason;
  std::optional<double> predicted_s;
  double measured_s = 0.0;
  std::string outcome;     // the execution status, or "skipped"
  std::string decided_by;  // auto, stepped, approved, skipped
};

class RunLog {
 public:
  // Opens (creating it and its folder if needed) the database at `path`. Throws RunLogError
  // naming the file when it cannot be opened or holds another schema version.
  explicit RunLog(const std::filesystem::path& path);
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  RunLog(RunLog&&) = delete;
  RunLog& operator=(RunLog&&) = delete;
  ~RunLog();

  // The id of the new run.
  std::int64_t beginRun(const RunStart& start);
  void recordAction(std::int64_t run, const ActionRecord& record);
  void recordSkip(std::int64_t run, const SkippedAction& skipped);
  // `final_state` Done or Aborted; a run whose metrics carry a fault is logged as faulted.
  void endRun(std::int64_t run, RunState final_state, const RunMetrics& metrics);

  // Runs left marked running by an earlier process, marked interrupted when this log opened.
  int interruptedOnOpen() const { return interrupted_; }
  std::vector<LoggedRun> runs() const;  // newest first
  std::vector<LoggedAction> actions(std::int64_t run) const;
  const std::filesystem::path& path() const { return path_; }

  // The default place: QStandardPaths::AppDataLocation / runs.sqlite.
  static std::filesystem::path defaultPath();

 private:
  void exec(const char* sql) const;
  int nextRow(std::int64_t run) const;

  std::filesystem::path path_;
  std::string connection_;  // the QtSql connection's unique name
  int interrupted_ = 0;
};

}  // namespace busboy
