// Power loss: the console killed with SIGKILL in the middle of a run leaves a database that
// opens; the next log to open it marks the run interrupted and keeps every action that had ended.
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <QProcess>
#include <QSqlQuery>
#include <QVariant>

#include "../support/temp_dir.h"
#include "run_database.h"
#include "run_log.h"

namespace busboy {
namespace {

int endedActions(const RunDatabase& db, std::int64_t run) {
  QSqlQuery q = db.query();
  q.prepare("SELECT COUNT(*) FROM actions WHERE run_id = ?");
  q.addBindValue(static_cast<qlonglong>(run));
  return q.exec() && q.next() ? q.value(0).toInt() : -1;
}

TEST(ConsoleCrash, KilledMidRunTheNextStartMarksItInterruptedAndKeepsItsActions) {
  const test::TempDir dir;
  const std::filesystem::path file = dir.path() / "runs.sqlite";
  QProcess console;
  console.setProcessChannelMode(QProcess::MergedChannels);
  // The arm in real time: each action takes seconds, so the kill lands inside one.
  console.start(BUSBOY_CONSOLE_EXE, {"--offscreen", "--policy", "consolidate", "--tier", "2",
                                     "--seed", "3", "--mode", "auto", "--run", "--quit-when-done",
                                     "--db", QString::fromStdString(file.string())});
  ASSERT_TRUE(console.waitForStarted(10000));
  int before = 0;
  {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline && console.state() == QProcess::Running) {
      if (std::filesystem::exists(file)) {
        const RunDatabase db(file);  // reads; marks nothing
        before = endedActions(db, 1);
        if (before >= 1) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  ASSERT_GE(before, 1) << console.readAll().toStdString();
  ASSERT_EQ(console.state(), QProcess::Running) << "the run ended before it could be killed";
  ::kill(static_cast<pid_t>(console.processId()), SIGKILL);
  ASSERT_TRUE(console.waitForFinished(10000));
  EXPECT_EQ(console.exitStatus(), QProcess::CrashExit);

  RunLog after(file);
  EXPECT_EQ(after.interruptedOnOpen(), 1);
  const std::optional<LoggedRun> run = after.run(1);
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->status, "interrupted");
  const std::vector<LoggedAction> actions = after.actions(1);
  EXPECT_GE(static_cast<int>(actions.size()), before);
  for (const LoggedAction& a : actions) EXPECT_FALSE(a.outcome.empty());
  QSqlQuery check = after.database().query();
  ASSERT_TRUE(check.exec("PRAGMA integrity_check") && check.next());
  EXPECT_EQ(check.value(0).toString().toStdString(), "ok");
}

}  // namespace
}  // namespace busboy
