// The run log: every clearing run, its actions, the frame each decision was made on, and the
// operator's and the devices' events, in one SQLite database through QtSql, so the history
// survives the console. Live runs of the console and batch runs of busboy-eval sit side by side
// (`source`).
//
// Durability: each action, frame row and event is committed when it happens (WAL mode), so a
// crash loses at most the action in progress. A run still marked running whose writer is gone
// (its session lock is free, run_log/session_lock.h) is marked interrupted when a log opens; a
// run another live process is writing is left alone.
//
// Threading: a RunLog is used from the thread that made it (a QtSql connection belongs to one
// thread); the console's engine makes it on its worker thread and writes each action as it ends,
// so a slow disk never stalls the window. Frame images are written by a FrameStore of their own.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/joints.h"
#include "model/table_state.h"
#include "run/run_metrics.h"
#include "run/run_state.h"
#include "run_database.h"

namespace busboy {

class SessionLock;

// Where a run came from: the console driving a cell, or busboy-eval's batch evaluation.
enum class RunSource { Live, Batch };
std::string_view toString(RunSource source);  // "live", "batch"

// What is known of a run when it starts.
struct RunStart {
  std::string policy;
  nlohmann::json parameters =
      nlohmann::json::object();  // the policy's: bin delay, drop penalty, ...
  RunMode mode = RunMode::Auto;
  std::uint64_t seed = 0;
  TableState scene{TableSize{}};
  std::string cell;       // which cell ran it: "simulated cell (twin)", "UR5 at ..."
  bool simulated = true;  // the cell is the twin (or the batch simulator), not a robot
  RunSource source = RunSource::Live;
  std::optional<int> tier;         // the scenario tier's index (Tier as int) it was generated for
  std::optional<int> scene_index;  // batch: the scene's index within its tier
  std::string table_label;         // "Tier 2, seed 3", "kitchen.json", ...
  // Batch: the evaluation's configuration (busboy-eval's options, version); null for live runs.
  nlohmann::json batch = nullptr;
};

// A run as the log holds it.
// The NOLINTs on the structs with a nlohmann::json member: clang-tidy 14 finds an exception that
// may escape their implicit members, through nlohmann::json's; busboy declares none of them
// noexcept, and the check has no place on a plain aggregate.
struct LoggedRun {  // NOLINT(bugprone-exception-escape)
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
  bool simulated = true;
  std::string source;  // live, batch
  std::optional<int> tier;
  std::optional<int> scene_index;
  std::string table_label;
  nlohmann::json batch;  // null for live runs
  double time_s = 0.0;
  double elapsed_s = 0.0;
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

struct LoggedAction {  // NOLINT(bugprone-exception-escape): see LoggedRun
  int row = 0;         // order within the run, skips included
  int index = 0;       // the action index it was offered at
  std::string action;  // describe(action)
  std::string kind;    // actionName(action)
  std::string reason;
  std::optional<double> predicted_s;
  double measured_s = 0.0;
  std::string outcome;               // the execution status, or "skipped"
  std::string decided_by;            // auto, stepped, approved, skipped
  nlohmann::json action_json;        // planning/action_json.h; null in a version-1 file
  std::optional<int> frame;          // the frame (LoggedFrame::seq) it was decided on
  std::optional<JointVector> arm_q;  // the arm's joints when the action began, rad
  std::optional<double> started_s;   // run time (the actions' measured time before it), s
  std::vector<std::string> effects;  // what the cell noticed: "cup-2 dropped", ...
};

// The operator's and the devices' events of a run.
enum class RunEventKind { Fault, Pause, Resume, Acknowledge, Skip, Abort };
std::string_view toString(RunEventKind kind);  // "fault", "pause", ...

struct LoggedEvent {
  int seq = 0;
  std::string at;      // ISO 8601, UTC
  double run_s = 0.0;  // wall-clock seconds since the run started
  std::string kind;
  std::string text;
};

// A decision's frame: the images on disk (FrameStore), the rest in the row.
struct LoggedFrame {        // NOLINT(bugprone-exception-escape): see LoggedRun
  int seq = 0;              // 0, 1, ... within the run
  std::string captured_at;  // ISO 8601, UTC
  std::string folder;       // relative to the database's folder (frameRoot's parent)
  nlohmann::json camera;    // the frame's camera.json: intrinsics and camera_to_table
  std::string detections;   // what the detector saw (perception/detection_file.h)
  std::string perceived;    // the table the run decided on (tracked ids), a scene file
  std::int64_t bytes = 0;   // the images' size on disk, 0 until written
};

class RunLog {
 public:
  // Opens (creating it and its folder if needed) the database at `path`, upgrading an older
  // schema in place. Throws RunLogError naming the file when it cannot be opened or is newer
  // than this build reads.
  explicit RunLog(const std::filesystem::path& path);
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  RunLog(RunLog&&) = delete;
  RunLog& operator=(RunLog&&) = delete;
  ~RunLog();

  // The id of the new run.
  std::int64_t beginRun(const RunStart& start);
  // `arm_q`, `frame`, `started_s`: where the console knows them.
  void recordAction(std::int64_t run, const ActionRecord& record,
                    const std::optional<int>& frame = std::nullopt,
                    const std::optional<JointVector>& arm_q = std::nullopt,
                    const std::optional<double>& started_s = std::nullopt);
  void recordSkip(std::int64_t run, const SkippedAction& skipped,
                  const std::optional<int>& frame = std::nullopt);
  void recordEvent(std::int64_t run, RunEventKind kind, double run_s, const std::string& text);
  // The frame row of decision `seq`; its images go to `folder` through a FrameStore.
  void recordFrame(std::int64_t run, const LoggedFrame& frame);
  void setFrameBytes(std::int64_t run, int seq, std::int64_t bytes);
  // `final_state` Done or Aborted; a run whose metrics carry a fault is logged as faulted.
  void endRun(std::int64_t run, RunState final_state, const RunMetrics& metrics);

  // Many writes in one commit (busboy-eval's thousands of episodes); rolled back when it is
  // destroyed without commit().
  class Transaction {
   public:
    explicit Transaction(RunLog& log);
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    Transaction(Transaction&&) = delete;
    Transaction& operator=(Transaction&&) = delete;
    ~Transaction();
    void commit();

   private:
    RunLog& log_;
    bool done_ = false;
  };

  // Runs left marked running by a process that is gone, marked interrupted when this log opened.
  int interruptedOnOpen() const { return interrupted_; }
  // The schema version the file had before this log opened it (0: a new file).
  int versionOnOpen() const { return db_->versionOnOpen(); }
  std::vector<LoggedRun> runs() const;  // newest first
  std::optional<LoggedRun> run(std::int64_t id) const;
  std::vector<LoggedAction> actions(std::int64_t run) const;
  std::vector<LoggedEvent> events(std::int64_t run) const;
  std::vector<LoggedFrame> frames(std::int64_t run) const;
  const std::filesystem::path& path() const { return db_->path(); }
  RunDatabase& database() { return *db_; }

  // The default place: QStandardPaths::AppDataLocation / runs.sqlite.
  static std::filesystem::path defaultPath();

 private:
  int nextRow(std::int64_t run) const;

  std::unique_ptr<RunDatabase> db_;
  std::unique_ptr<SessionLock> session_;
  int interrupted_ = 0;
};

// Another run database attached to a log's connection, to copy its runs in (busboy-eval merging
// shard databases). SQLite attaches nothing inside a transaction: attach first, then begin the
// log's Transaction. Frame images on disk are not copied (batch runs have none).
class AttachedRunDatabase {
 public:
  // Throws RunLogError naming `file` when it cannot be attached.
  AttachedRunDatabase(RunLog& log, const std::filesystem::path& file);
  AttachedRunDatabase(const AttachedRunDatabase&) = delete;
  AttachedRunDatabase& operator=(const AttachedRunDatabase&) = delete;
  AttachedRunDatabase(AttachedRunDatabase&&) = delete;
  AttachedRunDatabase& operator=(AttachedRunDatabase&&) = delete;
  ~AttachedRunDatabase();  // detaches

  // Copies run `run` of the attached file, with its actions, events and frame rows, into the
  // log as a new run (the columns both files have); the new run's id.
  std::int64_t copyRun(std::int64_t run);

 private:
  RunLog& log_;
  std::string schema_;
};

// Reads of a run database that change nothing (the History dock, the replay); throw RunLogError.
std::vector<LoggedRun> readRuns(const RunDatabase& db);  // newest first
std::optional<LoggedRun> readRun(const RunDatabase& db, std::int64_t id);
std::vector<LoggedAction> readActions(const RunDatabase& db, std::int64_t run);
std::vector<LoggedEvent> readEvents(const RunDatabase& db, std::int64_t run);
std::vector<LoggedFrame> readFrames(const RunDatabase& db, std::int64_t run);

// The folder a database's frames are kept in: runs.sqlite -> runs.frames/ beside it.
std::filesystem::path frameRoot(const std::filesystem::path& database);

}  // namespace busboy
