// The soak's phases: many runs back to back in one console with faults injected, and the console
// killed (SIGKILL) at random moments of runs. Each returns its figures and every problem seen.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "soak_console.h"

namespace busboy::soak {

struct RunsFigures {
  std::string station;
  int runs = 0;
  int cleared = 0;
  int items = 0;   // on the runs' tables at the start
  int binned = 0;  // of those, in the bin at the end
  int faults_injected = 0;
  int faults_reported = 0;  // paused or faulted the run with the fault's words on the banner
  int actions_done = 0;     // actions the runs' results hold
  int actions_logged = 0;   // actions the database holds for those runs
  long rss_kib_first = 0;   // after the first run
  long rss_kib_at_50 = 0;   // after run 50 (or the last, when fewer)
  long rss_kib_last = 0;
  std::vector<long> rss_kib_every_50;  // after runs 50, 100, ...
  double wall_s = 0.0;
  std::vector<std::string> fault_messages;  // the banner of each fault, once per kind
  std::vector<std::string> problems;
};

// `runs` runs of consolidate in Auto mode on tables of Tier 0 (cups), 1 and 2 in turn, seeds
// 1, 2, ...; a fault of kFaultCycle in turn every `fault_every`th run (0: none), on a Tier 2
// table, acknowledged and resumed through the window. `progress` prints a line every `progress`
// runs (0: never).
RunsFigures soakRuns(SoakConsole& console, const std::string& station, int runs, int fault_every,
                     int progress);

struct KillFigures {
  int runs = 0;
  int killed = 0;            // the console was still running when killed
  int interrupted = 0;       // of those, in the middle of the run (the log marks it interrupted)
  int databases_opened = 0;  // opened afterwards, integrity_check ok
  int actions_seen = 0;      // ended actions seen in the database before each kill
  int actions_kept = 0;      // of those, still there after it
  double wall_s = 0.0;
  std::vector<std::string> problems;
};

// `runs` times: busboy (`console`) starts a run of Tier 1 in a fresh database, paced so that a
// run takes seconds, and is killed with SIGKILL after a random time (seeded by `seed`); the
// database then opens, passes SQLite's integrity check, marks the run interrupted and holds
// every action that had ended before the kill.
KillFigures soakKills(const std::filesystem::path& console, const std::filesystem::path& dir,
                      int runs, unsigned seed);

}  // namespace busboy::soak
