// The main window's wiring of the run and the table: what the engine says goes to the panels.
#include <QFileInfo>
#include <QGuiApplication>
#include <QMessageBox>
#include <QStatusBar>

#include "common/log.h"
#include "main_window.h"
#include "model/scene_file.h"
#include "scenario/tiers.h"
#include "sim/evaluation.h"

namespace busboy {

void MainWindow::refresh() {
  if (replay_->active()) {
    refreshReplay();
    return;
  }
  const std::optional<RunSnapshot> snapshot = engine_.snapshot();
  // Before the first run, and between runs once a new table is loaded, the last look shows.
  const std::shared_ptr<const Sighting> look = engine_.lastLook();
  const bool running = engine_.runGoing();
  std::optional<RunSnapshot> shown = snapshot;
  if (!running && look) shown.reset();
  RunPresentation p = present(shown);
  if (running && !shown) p.buttons.start = false;  // a start is on its way
  plan_->apply(p);
  run_->apply(p);
  banner_->apply(p.banner, p.buttons.acknowledge);
  const ButtonStates& b = p.buttons;
  const std::pair<const char*, bool> enabled[] = {
      {"startAction", b.start}, {"goAction", b.next || b.approve},
      {"skipAction", b.skip},   {"pauseAction", b.pause_resume},
      {"abortAction", b.abort}, {"acknowledgeAction", b.acknowledge}};
  for (const auto& [name, on] : enabled) action(name)->setEnabled(on);
  action("pauseAction")
      ->setText(p.buttons.pause_resume_label == "Resume" ? tr("&Resume") : tr("&Pause"));
  action("generateAction")->setEnabled(!running);
  action("openAction")->setEnabled(!running);
  action("resetTableAction")->setEnabled(!running);

  const std::shared_ptr<const Sighting> sighting =
      shown && shown->sighting ? shown->sighting : look;
  const Action* offered =
      shown && shown->offered && !isFinal(shown->state) ? &shown->offered->action : nullptr;
  camera_->display(sighting, offered);
  const Plan* plan =
      shown && shown->offered && !isFinal(shown->state) ? shown->offered->plan.get() : nullptr;
  twin_->setPlan(offered, plan);
  std::optional<TableState> perceived =
      sighting ? std::optional<TableState>(sighting->table) : std::nullopt;
  std::optional<TableState> truth =
      running || shown ? engine_.truth() : std::optional<TableState>(table_.scene);
  if (!perceived) perceived = table_.scene;
  twin_->setTables(perceived, truth);
  if (sighting && (!shown || !isFinal(shown->state))) updatePreview(sighting);
}

void MainWindow::updatePreview(const std::shared_ptr<const Sighting>& sighting) {
  if (!sighting || sighting == previewed_) return;  // one computation per sighting and choice
  const PolicyChoice c = plan_->choice();
  std::shared_ptr<const TimeModel> model = engine_.timeModel(c.bin_delay_s);
  if (!model || !engine_.model()) return;
  previewed_ = sighting;
  preview_->compute(PreviewInput{sighting->table, std::move(model), engine_.model(), c.seed,
                                 c.drop_penalty_s, c.policy});
}

void MainWindow::pollDevices() {
  const DeviceReport r = engine_.devices();
  indicators_->apply(r);
  if (replay_->active()) return;  // the twin's arm is the replayed one
  twin_->setArm(r.arm_state ? std::optional<JointVector>(r.arm_state->joints) : std::nullopt,
                r.gripper_state ? r.gripper_state->width : defaultCell().gripper.max_opening);
}

void MainWindow::takeMessages() {
  std::vector<LogEntry> entries = engine_.takeMessages();
  for (const LogEntry& e : entries) {
    if (e.level >= LogLevel::Warning)
      statusBar()->showMessage(QString::fromStdString(e.text), 8000);
  }
  log_->add(std::move(entries));
}

void MainWindow::setTable(TableChoice table) {
  table_ = std::move(table);
  plan_->setSeed(table_.seed);
  previewed_.reset();
  engine_.look(table_.scene);
  setWindowTitle(tr("busboy: %1").arg(QString::fromStdString(table_.label)));
  refresh();
}

void MainWindow::generateTable(Tier tier, std::uint64_t seed) {
  // busboy-eval's scene 0 of this tier and seed, so a run here and there can be compared.
  TableChoice t;
  t.scene = generateTierScenes(tier, 1, seed, options_.twin.cell).scenes.front();
  t.tier = tier;
  t.seed = seed;
  t.label = "Tier " + std::string(toString(tier)) + ", seed " + std::to_string(seed);
  setTable(std::move(t));
}

bool MainWindow::openScene(const QString& path) {
  try {
    const SceneDocument doc = loadScene(path.toStdString(), options_.twin.cell);
    for (const std::string& w : doc.warnings) log(LogLevel::Warning, path.toStdString() + ": " + w);
    TableChoice t;
    t.scene = doc.state;
    t.seed = plan_->choice().seed;
    t.label = QFileInfo(path).fileName().toStdString();
    setTable(std::move(t));
    return true;
  } catch (const std::exception& e) {
    log(LogLevel::Error, e.what());
    statusBar()->showMessage(QString::fromStdString(e.what()), 10000);
    if (QGuiApplication::platformName() != "offscreen")
      QMessageBox::warning(this, tr("Cannot open the scene"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::saveScene(const QString& path) {
  try {
    busboy::saveScene(path.toStdString(), table_.scene, nlohmann::json::object(),
                      options_.twin.cell.tableware);
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
  } catch (const std::exception& e) {
    log(LogLevel::Error, e.what());
    if (QGuiApplication::platformName() != "offscreen")
      QMessageBox::warning(this, tr("Cannot save the scene"), QString::fromStdString(e.what()));
    return false;
  }
}

Result<void> MainWindow::startRun() {
  if (table_.scene.empty())
    return Result<void>::refused("start: the table is empty; generate or open one first");
  const PolicyChoice c = plan_->choice();
  RunRequest r;
  r.policy = c.policy;
  r.bin_delay_s = c.bin_delay_s;
  r.drop_penalty_s = c.drop_penalty_s;
  r.seed = c.seed;
  r.mode = c.mode;
  r.speed_fraction = c.speed_fraction;
  r.scene = table_.scene;
  r.tier = table_.tier;
  r.table_label = table_.label;
  const Result<void> started = engine_.start(r);
  refresh();
  return started;
}

Result<void> MainWindow::control(RunControl c) {
  const Result<void> r = engine_.control(c);
  refresh();
  return r;
}

void MainWindow::report(const Result<void>& result) {
  if (!result) statusBar()->showMessage(QString::fromStdString(result.reason), 6000);
}

}  // namespace busboy
