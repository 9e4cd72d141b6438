// busboy: the operator console. Parses its command line before Qt starts (so --offscreen can
// choose Qt's platform), wires the simulated station behind the engine, and opens the window.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <QApplication>
#include <QTimer>

#include "cli/build_info.h"
#include "common/format.h"
#include "console_options.h"
#include "long_run_memory.h"
#include "main_window.h"
#include "robot_station.h"
#include "run_log.h"
#include "simulated_station.h"

namespace {

using namespace busboy;

// Qt's offscreen platform says on every dock move that it has no window manager to tell; that is
// not news to anyone running with no display.
QtMessageHandler qt_messages = nullptr;  // Qt's own handler, set when ours is installed

void quietOffscreenNotes(QtMsgType type, const QMessageLogContext& context,
                         const QString& message) {
  if (message.contains("does not support propagateSizeHints")) return;
  if (qt_messages) {
    qt_messages(type, context, message);
  } else {
    std::cerr << message.toStdString() << "\n";
  }
}

bool haveDisplay() {
  return !qEnvironmentVariableIsEmpty("DISPLAY") ||
         !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
         !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

// Calls `then` once the twin has drawn two more frames (the state just reached), or after 5 s.
void afterTwinCatchesUp(MainWindow& window, const std::function<void()>& then) {
  const std::uint64_t from = window.twinView()->framesDrawn();
  auto* timer = new QTimer(&window);
  QObject::connect(timer, &QTimer::timeout, &window,
                   [&window, timer, from, then, ticks = 0]() mutable {
                     window.refresh();
                     if (window.twinView()->framesDrawn() < from + 2 && ++ticks < 100) return;
                     timer->stop();
                     timer->deleteLater();
                     then();
                   });
  timer->start(50);
}

bool writeScreenshot(MainWindow& window, const QString& file) {
  if (window.grab().save(file, "PNG")) {
    std::cout << "busboy: screenshot written to " << file.toStdString() << "\n";
    return true;
  }
  std::cerr << "busboy: cannot write the screenshot to " << file.toStdString() << "\n";
  return false;
}

std::string metricsLine(const RunMetrics& m) {
  return "time " + formatFixed(m.time_s, 1) + " s, " + std::to_string(m.actions) + " actions, " +
         std::to_string(m.trips) + " trips, " + std::to_string(m.binned) + " of " +
         std::to_string(m.items) + " binned, OpT " + formatFixed(m.opt, 2) + ", " +
         std::to_string(m.failures) + " failures, " + (m.cleared ? "cleared" : "not cleared") +
         ", elapsed " + formatSeconds(m.elapsed_s);
}

}  // namespace

int main(int argc, char** argv) {
  keepLargeBuffersMapped();
  // The line is read under a plain QCoreApplication (the help text needs one), before the GUI
  // application exists, so that --offscreen can still choose Qt's platform.
  ConsoleParse parsed;
  {
    QCoreApplication reader(argc, argv);
    parsed = parseConsoleOptions(QCoreApplication::arguments());
  }
  if (parsed.error) {
    std::cerr << "busboy: " << parsed.error->toStdString() << "\n";
    return 2;
  }
  if (parsed.help) {
    std::cout << parsed.help_text.toStdString();
    return 0;
  }
  if (parsed.version) {
    std::cout << cli::versionText("busboy");
    return 0;
  }
  const ConsoleOptions& o = parsed.options;
  // The cell file is read before anything starts, so that a bad one is refused at once.
  cli::ToolCell cell;
  try {
    cell =
        cli::loadToolCell(o.cell_file ? std::optional(o.cell_file->toStdString()) : std::nullopt);
  } catch (const CellFileError& e) {
    std::cerr << "busboy: " << e.what() << "\n";
    return 2;
  }
  if (o.offscreen) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  } else if (!haveDisplay()) {
    std::cerr
        << "busboy: no display (DISPLAY is not set); to run with none, add --offscreen, e.g. busboy --offscreen "
           "--mode auto --run --quit-when-done --screenshot shot.png\n";
    return 2;
  }
  qt_messages = qInstallMessageHandler(quietOffscreenNotes);
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("busboy");
  QApplication::setApplicationName("busboy");
  QApplication::setApplicationVersion(QString::fromStdString(std::string(cli::version())));

  std::filesystem::path db;
  if (!o.no_db) db = o.db ? std::filesystem::path(o.db->toStdString()) : RunLog::defaultPath();
  SimulatedStationOptions station;
  station.pace = o.pace;
  station.noise = o.noise;
  station.arm = cell.file.arm;
  station.cell = cell;
  if (o.record_dir) station.record_dir = o.record_dir->toStdString();
  if (o.playback) station.playback = o.playback->toStdString();
  std::function<std::unique_ptr<Station>()> make_station = [station] {
    return std::make_unique<SimulatedStation>(station);
  };
  if (o.robot) {
    RobotStationOptions robot;
    robot.connection.host = *o.robot;
    robot.connection.ports.rtde = o.rtde_port;
    robot.connection.ports.secondary = o.secondary_port;
    robot.connection.ports.dashboard = o.dashboard_port;
    robot.connection.ports.gripper = o.gripper_port;
    robot.noise = o.noise;
    robot.arm = cell.file.arm;
    robot.cell = cell;
    robot.realsense = o.realsense;
    if (o.gripper_serial) robot.gripper_serial = *o.gripper_serial;
    robot.record_dir = station.record_dir;
    make_station = [robot] { return std::make_unique<RobotStation>(robot); };
  }
  RunEngine engine(EngineOptions{make_station, db});
  MainWindow window(engine, WindowOptions{{}, o.reset_layout, TwinScene{{}, {}, cell.file.cell}});
  if (o.dark) window.setDarkTheme(true);
  window.show();
  if (o.scene_file) {
    if (!window.openScene(*o.scene_file)) {
      std::cerr << "busboy: cannot open the scene " << o.scene_file->toStdString()
                << " (the log says why)\n";
      if (o.run) return 1;
    }
  } else {
    window.generateTable(o.tier, o.seed);
  }
  window.planPanel()->setChoice(
      PolicyChoice{o.policy, o.bin_delay_s, o.drop_penalty_s, o.seed, o.mode, o.speed});

  int exit_code = 0;
  bool shot_taken = false;  // the Step or Approve mode's screenshot
  QObject::connect(&engine, &RunEngine::runEnded, &window, [&] {
    const std::optional<RunMetrics> m = engine.lastResult();
    const std::optional<RunSnapshot> s = engine.snapshot();
    const bool done = s && s->state == RunState::Done && m && !m->fault;
    if (m) {
      std::cout << "busboy: run " << (s ? std::string(toString(s->state)) : "ended") << ": "
                << m->policy << " on " << window.table().label << ": " << metricsLine(*m) << "\n";
      if (m->fault) std::cout << "busboy: fault: " << *m->fault << "\n";
      if (engine.lastRunId() > 0)
        std::cout << "busboy: logged as run " << engine.lastRunId() << " in " << db.string()
                  << "\n";
    }
    if (!o.quit_when_done && (!o.screenshot || shot_taken)) return;
    exit_code = done ? 0 : 1;
    afterTwinCatchesUp(window, [&] {
      if (o.screenshot && !writeScreenshot(window, *o.screenshot)) exit_code = 1;
      if (o.quit_when_done) QApplication::exit(exit_code);
    });
  });
  QObject::connect(&engine, &RunEngine::startFailed, &window, [&] {
    std::cerr << "busboy: cannot start the run: " << engine.lastError().value_or("") << "\n";
    if (o.quit_when_done) QApplication::exit(1);
  });
  // In Step and Approve modes the run waits for the operator: the screenshot shows the first
  // action on offer.
  if (o.run && o.screenshot && o.mode != RunMode::Auto && !o.quit_when_done) {
    QObject::connect(&engine, &RunEngine::runChanged, &window, [&] {
      const std::optional<RunSnapshot> s = engine.snapshot();
      if (shot_taken || !s || s->state != RunState::AwaitingOperator) return;
      shot_taken = true;
      afterTwinCatchesUp(window, [&] { writeScreenshot(window, *o.screenshot); });
    });
  }
  if (o.replay) {
    QTimer::singleShot(0, &window, [&] {
      if (!window.openReplay(*o.replay)) {
        std::cerr << "busboy: cannot replay run " << *o.replay << " (the log says why)\n";
        if (o.quit_when_done) QApplication::exit(1);
        return;
      }
      window.replay()->show(o.replay_step - 1);
      if (!o.screenshot) return;
      // The shot once the replayed frame is read and the twin has drawn it.
      const auto shoot = std::make_shared<QMetaObject::Connection>();
      const auto take = [&window, &o, shoot] {
        if (window.replay()->frameLoading()) return;
        QObject::disconnect(*shoot);
        afterTwinCatchesUp(window, [&window, &o] {
          const bool written = writeScreenshot(window, *o.screenshot);
          if (o.quit_when_done) QApplication::exit(written ? 0 : 1);
        });
      };
      *shoot = QObject::connect(window.replay(), &ReplayController::changed, &window, take);
      take();
    });
  } else if (o.run) {
    QTimer::singleShot(0, &window, [&] {
      if (const Result<void> r = window.startRun(); !r) {
        std::cerr << "busboy: " << r.reason << "\n";
        if (o.quit_when_done) QApplication::exit(1);
      }
    });
  } else if (o.screenshot) {
    QObject::connect(&engine, &RunEngine::looked, &window, [&] {
      afterTwinCatchesUp(window, [&] { writeScreenshot(window, *o.screenshot); });
    });
  }
  const int code = QApplication::exec();
  return code != 0 ? code : exit_code;
}
