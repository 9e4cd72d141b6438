// The main window's looks back: the replay of a past run (the docks show a logged decision instead
// of the engine, every run control is off, the banner says nothing is sent to any device) and
// the reports of the history.
#include <QDockWidget>
#include <QStatusBar>

#include "common/log.h"
#include "main_window.h"

namespace busboy {

bool MainWindow::openReplay(std::int64_t run) {
  if (engine_.runGoing()) {
    statusBar()->showMessage(tr("Cannot replay while a run is going on: end it first"), 8000);
    return false;
  }
  const std::filesystem::path database = engine_.databasePath();
  if (database.empty()) {
    statusBar()->showMessage(tr("Cannot replay: this console logs no runs (--no-db)"), 8000);
    return false;
  }
  try {
    replay_->open(database, run);
  } catch (const std::exception& e) {
    log(LogLevel::Error, std::string("replay: ") + e.what());
    statusBar()->showMessage(QString::fromStdString(e.what()), 10000);
    return false;
  }
  log(LogLevel::Info, "replay of run " + std::to_string(run) + ": " +
                          std::to_string(replay_->count()) +
                          " actions; nothing is sent to any device while replaying");
  if (QDockWidget* dock = findChild<QDockWidget*>("replayDock")) {
    dock->show();
    dock->raise();
  }
  setWindowTitle(tr("busboy: replay of run %1").arg(run));
  refresh();
  return true;
}

void MainWindow::closeReplay() {
  if (!replay_->active()) return;
  replay_->close();
  setWindowTitle(tr("busboy: %1").arg(QString::fromStdString(table_.label)));
  log(LogLevel::Info, "replay ended");
  previewed_.reset();
  refresh();
}

void MainWindow::refreshReplay() {
  const int step = replay_->step();
  const RunPresentation p = presentReplay(replay_->record(), step);
  plan_->apply(p);
  run_->apply(p);
  run_->timeline()->selectRow(step);  // the replayed action in the run's timeline
  banner_->notice(p.banner.value_or(""));
  for (const char* name :
       {"startAction", "goAction", "skipAction", "pauseAction", "abortAction", "acknowledgeAction",
        "generateAction", "openAction", "resetTableAction"}) {
    action(name)->setEnabled(false);
  }
  const ReplayStep& s = replay_->current();
  const Action* shown = s.action ? &*s.action : nullptr;
  camera_->display(replay_->sighting(), shown);
  twin_->setPlan(shown, nullptr);
  twin_->setTables(s.perceived, std::nullopt);
  twin_->setArm(s.arm_q, defaultCell().gripper.max_opening);
}

}  // namespace busboy

namespace busboy {

bool MainWindow::writeReport(const QString& html) {
  const std::vector<std::int64_t> selected = history_->selectedRuns();
  const std::optional<std::int64_t> run =
      selected.size() == 1 ? std::optional<std::int64_t>(selected.front()) : std::nullopt;
  if (!reporter_->write(engine_.databasePath(), history_->browser(), run, html.toStdString())) {
    statusBar()->showMessage(tr("A report is being written; wait for it"), 6000);
    return false;
  }
  statusBar()->showMessage(
      run ? tr("Writing the report of run %1...").arg(*run)
          : tr("Writing the report of %1 runs...").arg(history_->browser().rowCount()));
  return true;
}

}  // namespace busboy
