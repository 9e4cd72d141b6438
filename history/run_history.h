// The History dock's reading and deleting of a run database, through a RunDatabase connection
// (runlog/run_database.h): it migrates an older file like every reader, and unlike RunLog it
// never marks runs interrupted, so looking at the history changes no run.
//
// Reading is two queries whatever the number of runs: the summary rows, and the executed actions
// counted per run and primitive. A run's timeline and its parameters are read when it is
// compared. Deleting takes a run's actions, events and frames rows and the frames' folders.
//
// Threading: a RunHistory belongs to the thread that made it (its connection does). To read on
// a worker thread, make a RunHistory there.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_summary.h"

namespace busboy {

class RunDatabase;

// One action of a run's timeline.
struct TimelineAction {
  int row = 0;              // order within the run, skips included
  std::string kind;         // the primitive, "grasp", ...
  std::string action;       // describe(action)
  double started_s = 0.0;   // run time when it began, s (logged, or the measured time before it)
  double measured_s = 0.0;  // how long it took, s (0 for a skip)
  std::string outcome;      // succeeded, failed, empty grasp, ..., skipped
  std::string decided_by;   // auto, stepped, approved, skipped
};

// What a run's compare column needs beyond its summary.
struct RunDetails {
  RunSummary summary;
  nlohmann::json parameters;  // the policy's parameters (null when the row's text is no JSON)
  std::vector<TimelineAction> timeline;
};

// What deleteRuns removed.
struct DeletedRuns {
  int runs = 0;
  int actions = 0;
  int events = 0;
  int frames = 0;
  int folders = 0;                    // frame folders removed from disk
  std::vector<std::string> problems;  // folders that could not be removed, with the reason
};

class RunHistory {
 public:
  // Opens (creating it if needed) and migrates the database at `path`. Throws RunLogError
  // naming the file when it cannot be opened or is newer than this build reads.
  explicit RunHistory(const std::filesystem::path& path);
  RunHistory(const RunHistory&) = delete;
  RunHistory& operator=(const RunHistory&) = delete;
  RunHistory(RunHistory&&) = delete;
  RunHistory& operator=(RunHistory&&) = delete;
  ~RunHistory();

  const std::filesystem::path& path() const;

  // Every run, newest first, with its action counts. Throws RunLogError naming the file.
  std::vector<RunSummary> readRuns() const;
  // Runs `ids` in that order with their parameters and timelines; throws RunLogError naming the
  // file and the id of a run that is not there.
  std::vector<RunDetails> readDetails(const std::vector<std::int64_t>& ids) const;
  std::vector<TimelineAction> readTimeline(std::int64_t run) const;

  // Deletes runs `ids` with their rows and frame folders, in one transaction. A run still
  // running is another process's (or the engine's) to finish: throws RunLogError naming it and
  // deletes nothing. Ids that are not there are ignored.
  DeletedRuns deleteRuns(const std::vector<std::int64_t>& ids);

 private:
  std::unique_ptr<RunDatabase> db_;
};

}  // namespace busboy
