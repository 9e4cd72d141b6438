#include <signal.h>
#include <sys/types.h>

#include <random>
#include <thread>

#include <QProcess>
#include <QSqlQuery>
#include <QVariant>

#include "run_database.h"
#include "run_log.h"
#include "soak_runs.h"

namespace busboy::soak {

namespace {

// Ended actions of run 1 as the database holds them now; -1 when it cannot be read yet.
int endedActions(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return -1;
  try {
    const RunDatabase db(file);  // reads; marks nothing
    QSqlQuery q = db.query();
    q.prepare("SELECT COUNT(*) FROM actions WHERE run_id = 1");
    return q.exec() && q.next() ? q.value(0).toInt() : -1;
  } catch (const std::exception&) {
    return -1;  // created but not yet set up
  }
}

}  // namespace

KillFigures soakKills(const std::filesystem::path& console, const std::filesystem::path& dir,
                      int runs, unsigned seed) {
  KillFigures f;
  std::mt19937 rng(seed);
  // A Tier 1 run at pace 0.25 takes about 20 s: the kill falls anywhere from start-up to its end.
  std::uniform_int_distribution<int> kill_after_ms(200, 20000);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < runs; ++i) {
    const std::string at = "kill " + std::to_string(i + 1) + ": ";
    const std::filesystem::path file = dir / ("kill-" + std::to_string(i + 1) + ".sqlite");
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(QString::fromStdString(console.string()),
                  {"--offscreen", "--policy", "consolidate", "--tier", "1", "--seed",
                   QString::number(i + 1), "--mode", "auto", "--run", "--quit-when-done", "--pace",
                   "0.25", "--db", QString::fromStdString(file.string())});
    if (!process.waitForStarted(10000)) {
      f.problems.push_back(at + "the console did not start");
      continue;
    }
    ++f.runs;
    const auto kill_at =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kill_after_ms(rng));
    int seen = 0;
    while (std::chrono::steady_clock::now() < kill_at && process.state() == QProcess::Running) {
      seen = std::max(seen, endedActions(file));
      process.waitForFinished(50);
    }
    seen = std::max(seen, endedActions(file));
    if (process.state() == QProcess::Running) {
      ++f.killed;
      ::kill(static_cast<pid_t>(process.processId()), SIGKILL);
    }
    // (waitForFinished is false for a process that has already ended: the run may have quit by
    // itself before its kill moment came.)
    if (process.state() != QProcess::NotRunning && !process.waitForFinished(10000)) {
      f.problems.push_back(at + "the console did not die");
      continue;
    }
    if (!std::filesystem::exists(file)) continue;  // killed before it made its database
    try {
      RunLog after(file);
      QSqlQuery check = after.database().query();
      if (!check.exec("PRAGMA integrity_check") || !check.next() ||
          check.value(0).toString() != "ok") {
        f.problems.push_back(at + "integrity_check failed");
        continue;
      }
      ++f.databases_opened;
      const std::optional<LoggedRun> run = after.run(1);
      if (!run) continue;  // killed before the run was written
      const std::vector<LoggedAction> actions = after.actions(1);
      f.actions_seen += std::max(seen, 0);
      f.actions_kept += std::min(static_cast<int>(actions.size()), std::max(seen, 0));
      if (static_cast<int>(actions.size()) < seen) {
        f.problems.push_back(at + std::to_string(seen) + " actions had ended, " +
                             std::to_string(actions.size()) + " kept");
      }
      for (const LoggedAction& a : actions) {
        if (a.outcome.empty()) f.problems.push_back(at + "an action with no outcome");
      }
      if (run->status == "interrupted") ++f.interrupted;
      // Killed mid-run, the run is interrupted; killed as the console quit after the run ended,
      // it is whatever it ended as. Never still "running".
      if (run->status == "running" || (run->status != "interrupted" && run->ended_at.empty())) {
        f.problems.push_back(at + "the killed run is '" + run->status + "'");
      }
      if (run->status != "interrupted" && run->actions != static_cast<int>(actions.size())) {
        f.problems.push_back(at + "the ended run counts " + std::to_string(run->actions) +
                             " actions, " + std::to_string(actions.size()) + " are kept");
      }
    } catch (const std::exception& e) {
      f.problems.push_back(at + "the database does not open: " + e.what());
    }
  }
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return f;
}

}  // namespace busboy::soak
