// Fuzz target: a run database (runlog/run_database.h) that is corrupted or not busboy's, as the
// console's replay and History dock read it: the input is written as a scratch runs.sqlite, opened
// (and migrated) by RunDatabase, every run read with its actions, events and frames
// (runlog/run_log.h), then opened by RunHistory (history/run_history.h) for its summary rows and
// every run's details and timeline.
// A bug: anything but RunLogError escaping the open or a reader, or a sanitizer report. SQLite
// itself (the system's library, not instrumented) is trusted; what busboy makes of it is not.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <QCoreApplication>

#include "fuzz_support.h"
#include "run_database.h"
#include "run_history.h"
#include "run_log.h"

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  // QtSql loads its SQLite driver as a plugin, which needs an application object.
  static QCoreApplication app(*argc, *argv);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path& dir = busboy::fuzz::scratchDir("rundb");
  const fs::path file = dir / "runs.sqlite";
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    fs::remove(dir / ("runs.sqlite" + std::string(suffix)));
  busboy::fuzz::writeFile(file, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const busboy::RunDatabase db(file);
    std::vector<std::int64_t> ids;
    for (const busboy::LoggedRun& run : busboy::readRuns(db)) {
      ids.push_back(run.id);
      (void)busboy::readRun(db, run.id);
      (void)busboy::readActions(db, run.id);
      (void)busboy::readEvents(db, run.id);
      (void)busboy::readFrames(db, run.id);
    }
    const busboy::RunHistory history(file);
    (void)history.readRuns();
    (void)history.readDetails(ids);
  } catch (const busboy::RunLogError&) {
  }
  return 0;
}
