// What the console's window tests share: an engine on the simulated station with its own run
// log, a window with its own settings file, and waits on the run's state that keep the event
// loop turning (QTRY_*), all with no display (QT_QPA_PLATFORM=offscreen).
#pragma once

#include <memory>

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include "main_window.h"
#include "run_engine.h"
#include "simulated_station.h"

namespace busboy::test {

struct Console {
  explicit Console(const QTemporaryDir& dir, double pace = 0.0, bool reset_layout = false)
      : Console(dir, stationPaced(pace), reset_layout) {}
  Console(const QTemporaryDir& dir, const SimulatedStationOptions& station,
          bool reset_layout = false) {
    db = dir.filePath("runs.sqlite").toStdString();
    engine = std::make_unique<RunEngine>(
        EngineOptions{[station] { return std::make_unique<SimulatedStation>(station); }, db});
    window = std::make_unique<MainWindow>(
        *engine, WindowOptions{dir.filePath("busboy.ini"), reset_layout, {}});
    window->show();
  }
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;
  Console(Console&&) = delete;
  Console& operator=(Console&&) = delete;
  ~Console() {
    window->close();
    window.reset();
    engine.reset();
  }

  static SimulatedStationOptions stationPaced(double pace) {
    SimulatedStationOptions station;
    station.pace = pace;
    return station;
  }
  RunState state() const {
    const std::optional<RunSnapshot> s = engine->snapshot();
    return s ? s->state : RunState::Idle;
  }
  int actions() const {
    const std::optional<RunSnapshot> s = engine->snapshot();
    return s ? s->metrics.actions : 0;
  }
  bool awaiting(int actions_done) const {
    return state() == RunState::AwaitingOperator && actions() == actions_done;
  }

  std::filesystem::path db;
  std::unique_ptr<RunEngine> engine;
  std::unique_ptr<MainWindow> window;
};

// Counts the engine's runEnded where the test reads the count, on the GUI thread. The engine emits
// it from its own thread, and QSignalSpy appends a cross-thread signal on the emitting thread
// with no lock, which races with the test's reads (ThreadSanitizer reported it); a queued
// connection to an object of this thread moves the count here, after the window's own updates.
class RunEndCount {
 public:
  explicit RunEndCount(RunEngine& engine) {
    QObject::connect(
        &engine, &RunEngine::runEnded, &receiver_, [this] { ++count_; }, Qt::QueuedConnection);
  }
  RunEndCount(const RunEndCount&) = delete;
  RunEndCount& operator=(const RunEndCount&) = delete;
  RunEndCount(RunEndCount&&) = delete;
  RunEndCount& operator=(RunEndCount&&) = delete;
  ~RunEndCount() = default;

  int count() const { return count_; }

 private:
  QObject receiver_;
  int count_ = 0;
};

inline constexpr int kWaitMs = 60000;  // bounds every wait; a run step takes well under a second

}  // namespace busboy::test
