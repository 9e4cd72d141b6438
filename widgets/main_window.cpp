#include "main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QStatusBar>
#include <QStyleFactory>
#include <QToolBar>
#include <QVBoxLayout>

#include "common/log.h"

namespace busboy {
namespace {

constexpr int kLayoutVersion =
    3;  // bump when the docks change, so an old saved layout is not restored

QPalette darkPalette() {
  QPalette p;
  p.setColor(QPalette::Window, QColor(45, 45, 48));
  p.setColor(QPalette::WindowText, QColor(225, 225, 225));
  p.setColor(QPalette::Base, QColor(30, 30, 32));
  p.setColor(QPalette::AlternateBase, QColor(45, 45, 48));
  p.setColor(QPalette::ToolTipBase, QColor(60, 60, 64));
  p.setColor(QPalette::ToolTipText, QColor(235, 235, 235));
  p.setColor(QPalette::Text, QColor(225, 225, 225));
  p.setColor(QPalette::Button, QColor(55, 55, 58));
  p.setColor(QPalette::ButtonText, QColor(225, 225, 225));
  p.setColor(QPalette::Highlight, QColor(42, 130, 218));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Disabled, QPalette::Text, QColor(120, 120, 120));
  p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(120, 120, 120));
  p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(120, 120, 120));
  return p;
}

}  // namespace

MainWindow::MainWindow(RunEngine& engine, WindowOptions options, QWidget* parent)
    : QMainWindow(parent), engine_(engine), options_(std::move(options)) {
  settings_ = options_.settings_file.isEmpty()
                  ? std::make_unique<QSettings>()
                  : std::make_unique<QSettings>(options_.settings_file, QSettings::IniFormat);
  setWindowTitle(tr("busboy: table-clearing cell console"));
  setObjectName("busboyMainWindow");
  setDockNestingEnabled(true);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);

  camera_ = new CameraView(this);
  camera_->setTableware(options_.twin.cell.tableware);
  twin_ = new TwinView(options_.twin, this);
  plan_ = new PlanPanel(this);
  preview_ = new PreviewPanel(this);
  run_ = new RunPanel(this);
  log_ = new LogPanel(this);
  history_ = new HistoryPanel(this);
  calibration_ = new CalibrationDock(engine_, this);
  replay_ = new ReplayController(this);
  reporter_ = new HistoryReporter(this);
  replay_bar_ = new ReplayBar(*replay_, this);
  // The fault banner is the central widget, a red band between the docks shown only while there
  // is a fault; the docks share the rest of the window.
  banner_ = new FaultBanner(this);
  setCentralWidget(banner_);
  indicators_ = new DeviceIndicators(statusBar());

  addDock(plan_, tr("Plan"), "planDock", Qt::LeftDockWidgetArea);
  addDock(preview_, tr("Before choosing"), "previewDock", Qt::LeftDockWidgetArea);
  addDock(camera_, tr("Camera"), "cameraDock", Qt::TopDockWidgetArea);
  addDock(twin_, tr("Twin"), "twinDock", Qt::TopDockWidgetArea);
  addDock(run_, tr("Run"), "runDock", Qt::BottomDockWidgetArea);
  addDock(log_, tr("Log"), "logDock", Qt::BottomDockWidgetArea);
  addDock(history_, tr("History"), "historyDock", Qt::BottomDockWidgetArea);
  addDock(replay_bar_, tr("Replay"), "replayDock", Qt::BottomDockWidgetArea);
  addDock(calibration_, tr("Calibration"), "calibrationDock", Qt::LeftDockWidgetArea);
  placeDocksByDefault();
  buildMenus();
  // Most of the screen, as a console is used; the offscreen platform's screen is small.
  const QRect screen = QGuiApplication::primaryScreen()
                           ? QGuiApplication::primaryScreen()->availableGeometry()
                           : QRect();
  resize(std::max(1600, screen.width() * 9 / 10), std::max(1000, screen.height() * 9 / 10));
  default_state_ = saveState(kLayoutVersion);
  if (options_.reset_layout) {
    settings_->remove("window");
  }
  // A saved layout is restored at once; default dock sizes only hold once the window is shown
  // (showEvent).
  if (!options_.reset_layout) restoreLayout();
  setDarkTheme(settings_->value("window/dark", false).toBool());

  connect(
      &engine_, &RunEngine::runChanged, this, [this] { refresh(); }, Qt::QueuedConnection);
  connect(
      &engine_, &RunEngine::runStarted, this, [this] { refresh(); }, Qt::QueuedConnection);
  connect(
      &engine_, &RunEngine::runEnded, this, [this] { refresh(); }, Qt::QueuedConnection);
  // The History dock reads the database the engine writes, again as each run starts and ends.
  history_->setDatabase(engine_.databasePath());
  connect(&engine_, &RunEngine::runStarted, history_, &HistoryPanel::reload, Qt::QueuedConnection);
  connect(&engine_, &RunEngine::runEnded, history_, &HistoryPanel::reload, Qt::QueuedConnection);
  connect(history_, &HistoryPanel::replayRequested, this, [this](qint64 run) { openReplay(run); });
  connect(history_, &HistoryPanel::reportRequested, this,
          [this] { action("reportAction")->trigger(); });
  connect(
      &engine_, &RunEngine::looked, this, [this] { refresh(); }, Qt::QueuedConnection);
  connect(
      &engine_, &RunEngine::startFailed, this,
      [this] {
        statusBar()->showMessage(
            tr("Cannot start: %1").arg(QString::fromStdString(engine_.lastError().value_or(""))),
            10000);
        refresh();
      },
      Qt::QueuedConnection);
  connect(
      &engine_, &RunEngine::messagesAdded, this, [this] { takeMessages(); }, Qt::QueuedConnection);
  connect(plan_, &PlanPanel::startRequested, this, [this] { report(startRun()); });
  connect(plan_, &PlanPanel::controlRequested, this, [this](RunControl c) { report(control(c)); });
  connect(plan_, &PlanPanel::modeChanged, this, [this](RunMode m) {
    if (engine_.runGoing()) report(engine_.setMode(m));
  });
  connect(plan_, &PlanPanel::speedChanged, this, [this](double f) {
    if (engine_.runGoing()) report(engine_.setSpeedFraction(f));
  });
  connect(plan_, &PlanPanel::choiceChanged, this, [this] {
    // The time model or the penalty changed: the same sighting is worked out again.
    updatePreview(std::exchange(previewed_, nullptr));
  });
  connect(replay_, &ReplayController::changed, this, [this] {
    if (replay_->active()) refresh();
  });
  connect(replay_bar_, &ReplayBar::closeRequested, this, [this] { closeReplay(); });
  connect(banner_, &FaultBanner::acknowledged, this,
          [this] { report(control(RunControl::Acknowledge)); });
  connect(&device_timer_, &QTimer::timeout, this, [this] { pollDevices(); });
  device_timer_.start(33);  // the twin's arm follows at 30 Hz
  connect(&refresh_timer_, &QTimer::timeout, this, [this] {
    if (engine_.runGoing()) refresh();  // the elapsed time and the frame's age move on
  });
  refresh_timer_.start(250);
  refresh();
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addDock(QWidget* content, const QString& title, const QString& object_name,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(object_name);
  dock->setWidget(content);
  addDockWidget(area, dock);
  docks_.push_back(dock);
  return dock;
}

void MainWindow::placeDocksByDefault() {
  for (QDockWidget* d : docks_) {
    d->setFloating(false);
    d->show();
  }
  QDockWidget* plan = findChild<QDockWidget*>("planDock");
  QDockWidget* preview = findChild<QDockWidget*>("previewDock");
  QDockWidget* camera = findChild<QDockWidget*>("cameraDock");
  QDockWidget* twin = findChild<QDockWidget*>("twinDock");
  QDockWidget* run = findChild<QDockWidget*>("runDock");
  QDockWidget* log = findChild<QDockWidget*>("logDock");
  addDockWidget(Qt::LeftDockWidgetArea, plan);
  splitDockWidget(plan, preview, Qt::Vertical);
  addDockWidget(Qt::TopDockWidgetArea, camera);
  splitDockWidget(camera, twin, Qt::Horizontal);
  addDockWidget(Qt::BottomDockWidgetArea, run);
  splitDockWidget(run, log, Qt::Horizontal);
  // The History shares the Run's place: it is looked at between runs. (Beside the Log it made
  // the window wider than a 1366-pixel screen.)
  tabifyDockWidget(run, findChild<QDockWidget*>("historyDock"));
  run->raise();
  // The replay's controls share the Log's place; opening a replay brings them to the front.
  QDockWidget* replay = findChild<QDockWidget*>("replayDock");
  tabifyDockWidget(log, replay);
  log->raise();
  // The calibration is done now and then, between runs: it shares the Before choosing's place.
  tabifyDockWidget(preview, findChild<QDockWidget*>("calibrationDock"));
  preview->raise();
}

void MainWindow::sizeDocksByDefault() {
  const auto dock = [this](const char* name) { return findChild<QDockWidget*>(name); };
  resizeDocks({dock("planDock"), dock("previewDock")}, {height() * 62 / 100, height() * 30 / 100},
              Qt::Vertical);
  resizeDocks({dock("cameraDock"), dock("twinDock")}, {width() * 36 / 100, width() * 37 / 100},
              Qt::Horizontal);
  resizeDocks({dock("runDock"), dock("logDock")}, {width() * 36 / 100, width() * 37 / 100},
              Qt::Horizontal);
  resizeDocks({dock("planDock")}, {width() * 27 / 100}, Qt::Horizontal);
  resizeDocks({dock("cameraDock"), dock("runDock")}, {height() * 62 / 100, height() * 30 / 100},
              Qt::Vertical);
}

void MainWindow::buildMenus() {
  const auto make = [this](const QString& text, const QString& name, const QString& tip,
                           const QKeySequence& key = {}) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    if (!key.isEmpty()) {
      a->setShortcut(key);
      a->setShortcutContext(Qt::WindowShortcut);
    }
    addAction(a);
    return a;
  };
  QAction* open =
      make(tr("&Open scene..."), "openAction",
           tr("Put the table of a scene file in front of the cell"), QKeySequence::Open);
  QAction* save =
      make(tr("&Save scene..."), "saveAction",
           tr("Save the table in front of the cell as a scene file"), QKeySequence::Save);
  QAction* write_report = make(
      tr("&Report on the history..."), "reportAction",
      tr("The History dock's selected run, or its filtered runs, as an HTML and a PDF report"));
  QAction* quit = make(tr("&Quit"), "quitAction",
                       tr("Quit the console (a run going on is aborted)"), QKeySequence::Quit);
  QAction* generate =
      make(tr("&Generate..."), "generateAction",
           tr("Generate a table of one of the paper's tiers from a seed"), QKeySequence("Ctrl+G"));
  QAction* reset_table =
      make(tr("&Reset simulated table"), "resetTableAction",
           tr("Put the table back as it was before the last run"), QKeySequence("Ctrl+R"));
  QAction* start =
      make(tr("&Start"), "startAction", tr("Start a run on the table in front of the cell"),
           QKeySequence("Ctrl+Return"));
  QAction* go = make(tr("&Next / Approve"), "goAction",
                     tr("Execute the action on offer (Next in Step mode, Approve in Approve mode)"),
                     QKeySequence(Qt::Key_Space));
  QAction* skip = make(tr("S&kip"), "skipAction", tr("Skip the action on offer (Approve mode)"),
                       QKeySequence(Qt::Key_S));
  QAction* pause = make(tr("&Pause / Resume"), "pauseAction", tr("Pause at once, or resume"),
                        QKeySequence(Qt::Key_P));
  QAction* abort = make(tr("&Abort"), "abortAction", tr("End the run now; the arm stops"),
                        QKeySequence("Ctrl+Shift+A"));
  QAction* ack = make(tr("A&cknowledge fault"), "acknowledgeAction",
                      tr("You have seen the fault: reset the devices and pause"));
  QAction* reset_layout =
      make(tr("&Reset layout"), "resetLayoutAction", tr("Put every dock back where it starts"));
  QAction* dark =
      make(tr("&Dark theme"), "darkAction", tr("A dark theme (Fusion) for dim control rooms"));
  dark->setCheckable(true);
  QAction* shortcuts = make(tr("&Keyboard shortcuts"), "shortcutsAction", tr("The console's keys"),
                            QKeySequence::HelpContents);
  QAction* about = make(tr("&About busboy"), "aboutAction", tr("What this is"));

  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(open);
  file->addAction(save);
  file->addSeparator();
  file->addAction(write_report);
  file->addSeparator();
  file->addAction(quit);
  QMenu* table = menuBar()->addMenu(tr("&Table"));
  table->addAction(generate);
  table->addAction(reset_table);
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  for (QAction* a : {start, go, skip, pause, abort, ack}) run->addAction(a);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : docks_) view->addAction(d->toggleViewAction());
  view->addSeparator();
  view->addAction(dark);
  view->addAction(reset_layout);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(shortcuts);
  help->addAction(about);

  QToolBar* bar = addToolBar(tr("Run"));
  bar->setObjectName("runToolBar");
  for (QAction* a : {start, go, skip, pause, abort}) bar->addAction(a);
  bar->addSeparator();
  bar->addAction(generate);

  connect(open, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scene"), {},
                                                      tr("Scene files (*.json);;All files (*)"));
    if (!path.isEmpty()) openScene(path);
  });
  connect(save, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save scene"), "table.json",
                                                      tr("Scene files (*.json)"));
    if (!path.isEmpty()) saveScene(path);
  });
  connect(write_report, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Write a report"),
                                                      "busboy-report.html", tr("HTML (*.html)"));
    if (!path.isEmpty()) writeReport(path);
  });
  connect(reporter_, &HistoryReporter::written, this, [this](bool ok, const QString& message) {
    log(ok ? LogLevel::Info : LogLevel::Error, message.toStdString());
    statusBar()->showMessage(message, 10000);
  });
  connect(quit, &QAction::triggered, this, &QWidget::close);
  connect(generate, &QAction::triggered, this, [this] {
    bool ok = false;
    QStringList tiers;
    for (const Tier t : allTiers()) tiers << QString::fromStdString(std::string(toString(t)));
    const QString tier =
        QInputDialog::getItem(this, tr("Generate a table"), tr("The paper's tier"), tiers,
                              static_cast<int>(tiers.size()) - 1, false, &ok);
    if (!ok) return;
    const int seed = QInputDialog::getInt(this, tr("Generate a table"), tr("Seed"),
                                          static_cast<int>(table_.seed), 0, 2147483647, 1, &ok);
    if (ok) generateTable(*parseTier(tier.toStdString()), static_cast<std::uint64_t>(seed));
  });
  connect(reset_table, &QAction::triggered, this, [this] { setTable(table_); });
  connect(start, &QAction::triggered, this, [this] { report(startRun()); });
  connect(go, &QAction::triggered, this, [this] {
    const RunPresentation p = present(engine_.snapshot());
    report(control(p.buttons.approve ? RunControl::Approve : RunControl::Next));
  });
  connect(skip, &QAction::triggered, this, [this] { report(control(RunControl::Skip)); });
  connect(pause, &QAction::triggered, this, [this] {
    const RunPresentation p = present(engine_.snapshot());
    report(
        control(p.buttons.pause_resume_label == "Resume" ? RunControl::Resume : RunControl::Pause));
  });
  connect(abort, &QAction::triggered, this, [this] { report(control(RunControl::Abort)); });
  connect(ack, &QAction::triggered, this, [this] { report(control(RunControl::Acknowledge)); });
  connect(reset_layout, &QAction::triggered, this, [this] { resetLayout(); });
  connect(dark, &QAction::toggled, this, [this](bool on) { setDarkTheme(on); });
  connect(shortcuts, &QAction::triggered, this, [this] { showShortcuts(); });
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(
        this, tr("About busboy"),
        tr("busboy %1\nAn operator console with a digital twin for a UR5 cell that clears tables "
           "(the Busboy Problem, Srinivas et al.).")
            .arg(QApplication::applicationVersion()));
  });
}

QAction* MainWindow::action(const QString& object_name) const {
  return findChild<QAction*>(object_name);
}

void MainWindow::showShortcuts() {
  QMessageBox::information(this, tr("Keyboard shortcuts"),
                           tr("Space\tNext (Step mode) or Approve (Approve mode)\n"
                              "P\tPause / Resume\n"
                              "S\tSkip (Approve mode)\n"
                              "Ctrl+Shift+A\tAbort the run\n"
                              "Ctrl+Return\tStart a run\n"
                              "Ctrl+G\tGenerate a table\n"
                              "Ctrl+R\tReset the simulated table\n"
                              "Ctrl+O / Ctrl+S\tOpen / save a scene file\n"
                              "Ctrl+Q\tQuit"));
}

void MainWindow::setDarkTheme(bool dark) {
  dark_ = dark;
  if (QAction* a = action("darkAction"); a && a->isChecked() != dark) a->setChecked(dark);
  if (dark) {
    QApplication::setStyle(QStyleFactory::create("Fusion"));
    QApplication::setPalette(darkPalette());
  } else {
    QApplication::setPalette(QApplication::style()->standardPalette());
  }
  settings_->setValue("window/dark", dark);
}

void MainWindow::resetLayout() {
  restoreState(default_state_, kLayoutVersion);
  placeDocksByDefault();
  sizeDocksByDefault();
  settings_->remove("window/geometry");
  settings_->remove("window/state");
}

void MainWindow::saveLayout() {
  settings_->setValue("window/geometry", saveGeometry());
  settings_->setValue("window/state", saveState(kLayoutVersion));
  settings_->sync();
}

void MainWindow::restoreLayout() {
  const QByteArray geometry = settings_->value("window/geometry").toByteArray();
  const QByteArray state = settings_->value("window/state").toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  if (!state.isEmpty()) restored_ = restoreState(state, kLayoutVersion);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (shown_before_) return;
  shown_before_ = true;
  if (!restored_) QTimer::singleShot(0, this, [this] { sizeDocksByDefault(); });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveLayout();
  if (engine_.runGoing()) (void)engine_.control(RunControl::Abort);
  event->accept();
}

}  // namespace busboy
