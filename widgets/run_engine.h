// The console's engine: one worker thread that owns the station (the backend), runs each
// clearing run from start to end, writes the run log, and takes the operator's controls from the
// GUI thread. Perception, planning and execution all happen on that thread; the GUI is told that
// something changed by queued, coalesced signals and reads the state it shows with the getters,
// which only copy under a lock. Nothing here decides what is shown: console/ does.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <QObject>

#include "device_report.h"
#include "log_book.h"
#include "run/clearing_run.h"
#include "station.h"

namespace busboy {

class FrameStore;
class RunLog;

struct EngineOptions {
  std::function<std::unique_ptr<Station>()> make_station;  // called once, on the engine thread
  std::filesystem::path database;                          // the run log; empty: no log
  bool record_frames = true;  // keep each decision's frame beside the log (FrameStore)
};

class RunEngine : public QObject {
  Q_OBJECT

 public:
  explicit RunEngine(EngineOptions options, QObject* parent = nullptr);
  RunEngine(const RunEngine&) = delete;
  RunEngine& operator=(const RunEngine&) = delete;
  RunEngine(RunEngine&&) = delete;
  RunEngine& operator=(RunEngine&&) = delete;
  // Aborts a run going on and joins the engine thread.
  ~RunEngine() override;

  // Starts a run (refused while one is going on). Its start or its failure is signalled.
  Result<void> start(const RunRequest& request);
  // The operator's controls, forwarded to the run going on.
  Result<void> control(RunControl control);
  Result<void> setMode(RunMode mode);
  Result<void> setSpeedFraction(double fraction);
  // Looks at `scene` before a run (the camera's frame of it, detected); looked() follows.
  void look(const TableState& scene);
  // Runs `task` with the station on the engine thread (the calibration dock's frames and touches),
  // refused while a run is going on or about to start; stationUsed() follows. What it throws is
  // logged.
  Result<void> useStation(std::function<void(Station&)> task);

  bool runGoing() const;  // or about to start
  // The run on show: the one going on, else the last one; nullopt before the first.
  std::optional<RunSnapshot> snapshot() const;
  // The last look before a run, while no run has looked since.
  std::shared_ptr<const Sighting> lastLook() const;
  DeviceReport devices() const;
  // The simulated world's true table in the current session, where there is one.
  std::optional<TableState> truth() const;
  std::optional<RunMetrics> lastResult() const;
  std::optional<std::string> lastError() const;
  // The log messages since the last call, oldest first.
  std::vector<LogEntry> takeMessages();
  // The station's time model for "Before choosing" (null until the station is made).
  std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const;
  const PlanningModel* model() const;
  // Blocks until the engine thread has done what was asked before (tests and --quit-when-done).
  void waitIdle() const;
  std::filesystem::path databasePath() const { return options_.database; }
  std::int64_t lastRunId() const { return last_run_id_.load(); }
  // The session's cell, for tests that inject faults (null when no session).
  Cell* cellForTesting();

 signals:
  void runChanged();  // the snapshot changed
  void runStarted();
  void runEnded();     // lastResult() holds its metrics
  void startFailed();  // lastError() says why
  void looked();
  void stationUsed();
  void messagesAdded();

 private:
  class Observer;
  void post(std::function<void()> task);
  void loop();
  void ensureStation();
  void runTask(const RunRequest& request);
  void lookTask(const TableState& scene);
  void addMessage(LogLevel level, std::string text);
  void notifyRunChanged();

  EngineOptions options_;
  std::unique_ptr<Station> station_;    // engine thread only, once made
  std::unique_ptr<RunLog> log_;         // engine thread only
  std::unique_ptr<FrameStore> frames_;  // made and ended with the log

  mutable std::mutex mutex_;
  mutable std::condition_variable tasks_changed_;
  std::deque<std::function<void()>> tasks_;
  bool busy_ = false;
  bool start_pending_ = false;
  bool stopping_ = false;
  std::shared_ptr<RunSession> session_;
  std::shared_ptr<ClearingRun> run_;
  std::optional<RunSnapshot> last_snapshot_;
  std::shared_ptr<const Sighting> look_;
  std::optional<RunMetrics> result_;
  std::optional<std::string> error_;
  // The log's own lock, a leaf: any thread logs, from under any lock of its own (a driver logs
  // while holding its connection's), so logging must never wait for mutex_, which the GUI
  // holds while it asks the drivers for their state.
  mutable std::mutex messages_mutex_;
  std::vector<LogEntry> messages_;
  const PlanningModel* model_ = nullptr;
  std::function<std::shared_ptr<const TimeModel>(double)> time_models_;
  mutable std::atomic<bool> change_pending_{false};
  std::atomic<bool> messages_pending_{false};
  std::atomic<std::int64_t> last_run_id_{0};
  std::thread thread_;  // last: started when everything above is ready
};

}  // namespace busboy
