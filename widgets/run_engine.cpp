#include "run_engine.h"

#include <QTime>

#include "common/check.h"
#include "common/format.h"
#include "common/log.h"
#include "frame_store.h"
#include "model/scene_file.h"
#include "planning/action.h"
#include "run_log.h"
#include "run_recorder.h"

namespace busboy {

// Runs on the engine thread, inside ClearingRun::run(): tells the GUI that the snapshot changed
// and puts what happens in the log panel (the run log's RunRecorder writes the database). It
// must not block (design of run/clearing_run.h).
class RunEngine::Observer final : public RunObserver {
 public:
  explicit Observer(RunEngine& engine) : engine_(engine) {}

  void transitioned(const RunTransition& t) override {
    engine_.addMessage(LogLevel::Info, "run: " + std::string(toString(t.from)) + " -> " +
                                           std::string(toString(t.to)) +
                                           (t.why.empty() ? "" : " (" + t.why + ")"));
    engine_.notifyRunChanged();
  }
  void perceived(const Sighting& s) override {
    engine_.addMessage(LogLevel::Info,
                       "perceived " + std::to_string(s.table.itemCount()) + " items");
    engine_.notifyRunChanged();
  }
  void decided(const Decision& d, std::optional<double> predicted_s) override {
    std::string text = "offered: " + describe(d.action);
    if (!d.reason.empty()) text += " (" + d.reason + ")";
    if (predicted_s) text += ", predicted " + formatSeconds(*predicted_s);
    engine_.addMessage(LogLevel::Info, text);
    engine_.notifyRunChanged();
  }
  void stepped(int, const StepProgress&) override { engine_.notifyRunChanged(); }
  void skipped(const SkippedAction&) override { engine_.notifyRunChanged(); }
  void actionEnded(const ActionRecord& record, const RunMetrics&) override {
    for (const std::string& e : record.effects.events)
      engine_.addMessage(LogLevel::Warning,
                         "action " + std::to_string(record.index + 1) + ": " + e);
    engine_.notifyRunChanged();
  }

 private:
  RunEngine& engine_;
};

RunEngine::RunEngine(EngineOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {
  BUSBOY_CHECK(static_cast<bool>(options_.make_station),
               "the engine needs a way to make its station");
  setLogSink([this](LogLevel level, std::string_view message) {
    addMessage(level, std::string(message));
  });
  thread_ = std::thread([this] { loop(); });
}

RunEngine::~RunEngine() {
  std::shared_ptr<ClearingRun> run;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    tasks_.clear();
    run = run_;
  }
  if (run) (void)run->abort();
  tasks_changed_.notify_all();
  thread_.join();
  setLogSink({});
}

void RunEngine::post(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  tasks_changed_.notify_all();
}

void RunEngine::loop() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock lock(mutex_);
      tasks_changed_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
      if (stopping_) break;
      task = std::move(tasks_.front());
      tasks_.pop_front();
      busy_ = true;
    }
    task();
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    tasks_changed_.notify_all();
  }
  // The station and the log belong to this thread (GL context, QtSql connection).
  std::lock_guard lock(mutex_);
  session_.reset();
  frames_.reset();
  log_.reset();
  station_.reset();
}

void RunEngine::waitIdle() const {
  std::unique_lock lock(mutex_);
  tasks_changed_.wait(lock, [&] { return stopping_ || (tasks_.empty() && !busy_); });
}

void RunEngine::ensureStation() {
  if (station_) return;
  std::unique_ptr<Station> station = options_.make_station();
  if (!options_.database.empty()) {
    log_ = std::make_unique<RunLog>(options_.database);
    if (options_.record_frames) frames_ = std::make_unique<FrameStore>(options_.database);
    if (log_->versionOnOpen() > 0 && log_->versionOnOpen() < kRunLogSchemaVersion) {
      addMessage(LogLevel::Info, "run log: upgraded from schema version " +
                                     std::to_string(log_->versionOnOpen()) + " to " +
                                     std::to_string(kRunLogSchemaVersion));
    }
    if (log_->interruptedOnOpen() > 0) {
      addMessage(LogLevel::Warning,
                 "run log: " + std::to_string(log_->interruptedOnOpen()) +
                     " run(s) of an earlier session were interrupted; marked so");
    }
    addMessage(LogLevel::Info, "run log: " + options_.database.string());
  }
  addMessage(LogLevel::Info, "station: " + station->name());
  std::lock_guard lock(mutex_);
  model_ = &station->model();
  Station* raw = station.get();
  time_models_ = [raw](double bin_delay) { return raw->timeModel(bin_delay); };
  station_ = std::move(station);
}

Result<void> RunEngine::start(const RunRequest& request) {
  {
    std::lock_guard lock(mutex_);
    if (run_ || start_pending_) return Result<void>::refused("start: a run is going on");
    start_pending_ = true;  // taken now, so a second start before the task runs is refused too
  }
  post([this, request] { runTask(request); });
  return Result<void>::success();
}

void RunEngine::look(const TableState& scene) {
  post([this, scene] { lookTask(scene); });
}

Result<void> RunEngine::useStation(std::function<void(Station&)> task) {
  if (runGoing())
    return Result<void>::refused("a run is going on: the station is busy until it ends");
  post([this, task = std::move(task)] {
    try {
      ensureStation();
      task(*station_);
    } catch (const std::exception& e) {
      addMessage(LogLevel::Error, std::string("station: ") + e.what());
    }
    emit stationUsed();
  });
  return Result<void>::success();
}

void RunEngine::lookTask(const TableState& scene) {
  try {
    ensureStation();
    std::optional<Sighting> seen = station_->look(scene);
    {
      std::lock_guard lock(mutex_);
      look_ = seen ? std::make_shared<const Sighting>(std::move(*seen)) : nullptr;
    }
  } catch (const std::exception& e) {
    addMessage(LogLevel::Error, std::string("look: ") + e.what());
  }
  emit looked();
}

void RunEngine::runTask(const RunRequest& request) {
  std::unique_ptr<RunSession> session;
  try {
    ensureStation();
    session = station_->open(request);
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      error_ = e.what();
      start_pending_ = false;
    }
    addMessage(LogLevel::Error, std::string("cannot start: ") + e.what());
    emit startFailed();
    return;
  }
  std::int64_t id = 0;
  if (log_) {
    try {
      RunStart start;
      start.policy = request.policy;
      start.parameters = session->parameters();
      start.mode = request.mode;
      start.seed = request.seed;
      start.scene = request.scene;
      start.cell = std::string(session->cell().name());
      start.simulated = station_->simulated();
      start.source = RunSource::Live;
      if (request.tier) start.tier = static_cast<int>(*request.tier);
      start.table_label = request.table_label;
      id = log_->beginRun(start);
    } catch (const std::exception& e) {
      addMessage(LogLevel::Error, std::string("run log: ") + e.what());
    }
  }
  last_run_id_ = id;
  auto run = std::make_shared<ClearingRun>(session->cell(), session->policy(), session->settings());
  Observer observer(*this);
  run->addObserver(observer);
  std::optional<RunRecorder> recorder;
  if (id > 0) {
    recorder.emplace(*log_, id, frames_.get(), session->cell().arm(),
                     [this](const std::string& error) { addMessage(LogLevel::Error, error); });
    run->addObserver(*recorder);
  }
  if (session->cell().arm()) {
    if (const Result<void> r = run->setSpeedFraction(request.speed_fraction); !r)
      addMessage(LogLevel::Warning, r.reason);
  }
  {
    std::lock_guard lock(mutex_);
    session_ = std::move(session);
    run_ = run;
    start_pending_ = false;
    look_.reset();
    result_.reset();
    error_.reset();
  }
  addMessage(LogLevel::Info, "run started: " + request.policy + " on " + request.table_label +
                                 ", " + std::string(toString(request.mode)) + " mode, seed " +
                                 std::to_string(request.seed));
  emit runStarted();
  RunMetrics metrics;
  try {
    metrics = run->run();
  } catch (const std::exception& e) {
    // A bug (a forbidden action, a broken invariant): the run ends, the console stays up.
    metrics = run->snapshot().metrics;
    metrics.fault = std::string("internal error: ") + e.what();
    addMessage(LogLevel::Error, *metrics.fault);
  }
  const RunState final_state = isFinal(run->state()) ? run->state() : RunState::Aborted;
  if (recorder) recorder->finish();
  if (id > 0) {
    try {
      log_->endRun(id, final_state, metrics);
    } catch (const std::exception& e) {
      addMessage(LogLevel::Error, std::string("run log: ") + e.what());
    }
  }
  addMessage(metrics.fault ? LogLevel::Error : LogLevel::Info,
             "run " + std::string(toString(final_state)) + ": " + std::to_string(metrics.binned) +
                 " binned in " + std::to_string(metrics.trips) + " trips, " +
                 std::to_string(metrics.failures) + " failures");
  {
    std::lock_guard lock(mutex_);
    last_snapshot_ = run->snapshot();
    run_.reset();
    result_ = metrics;
  }
  notifyRunChanged();
  emit runEnded();
}

Result<void> RunEngine::control(RunControl c) {
  std::shared_ptr<ClearingRun> run;
  {
    std::lock_guard lock(mutex_);
    run = run_;
  }
  if (!run) return Result<void>::refused(std::string(toString(c)) + ": no run is going on");
  switch (c) {
    case RunControl::Next: return run->next();
    case RunControl::Approve: return run->approve();
    case RunControl::Skip: return run->skip();
    case RunControl::Pause: return run->pause();
    case RunControl::Resume: return run->resume();
    case RunControl::Abort: return run->abort();
    case RunControl::Acknowledge: return run->acknowledge();
  }
  return Result<void>::refused("unknown control");
}

Result<void> RunEngine::setMode(RunMode mode) {
  std::lock_guard lock(mutex_);
  if (!run_) return Result<void>::refused("mode: no run is going on");
  return run_->setMode(mode);
}

Result<void> RunEngine::setSpeedFraction(double fraction) {
  std::lock_guard lock(mutex_);
  if (!run_) return Result<void>::refused("speed: no run is going on");
  return run_->setSpeedFraction(fraction);
}

bool RunEngine::runGoing() const {
  std::lock_guard lock(mutex_);
  return run_ != nullptr || start_pending_;
}

std::optional<RunSnapshot> RunEngine::snapshot() const {
  change_pending_ = false;
  std::lock_guard lock(mutex_);
  if (run_) return run_->snapshot();
  return last_snapshot_;
}

std::shared_ptr<const Sighting> RunEngine::lastLook() const {
  std::lock_guard lock(mutex_);
  return look_;
}

DeviceReport RunEngine::devices() const {
  std::lock_guard lock(mutex_);
  if (!session_) return reportBeforeFirstRun();
  Cell& cell = session_->cell();
  return reportDevices(cell.arm(), cell.gripper(), cell.camera());
}

std::optional<TableState> RunEngine::truth() const {
  std::lock_guard lock(mutex_);
  return session_ ? session_->truth() : std::nullopt;
}

std::optional<RunMetrics> RunEngine::lastResult() const {
  std::lock_guard lock(mutex_);
  return result_;
}

std::optional<std::string> RunEngine::lastError() const {
  std::lock_guard lock(mutex_);
  return error_;
}

std::vector<LogEntry> RunEngine::takeMessages() {
  messages_pending_ = false;
  std::lock_guard lock(messages_mutex_);
  return std::exchange(messages_, {});
}

std::shared_ptr<const TimeModel> RunEngine::timeModel(double bin_delay_s) const {
  std::lock_guard lock(mutex_);
  return time_models_ ? time_models_(bin_delay_s) : nullptr;
}

const PlanningModel* RunEngine::model() const {
  std::lock_guard lock(mutex_);
  return model_;
}

Cell* RunEngine::cellForTesting() {
  std::lock_guard lock(mutex_);
  return session_ ? &session_->cell() : nullptr;
}

void RunEngine::addMessage(LogLevel level, std::string text) {
  LogEntry entry{QTime::currentTime().toString("hh:mm:ss.zzz").toStdString(), level,
                 std::move(text)};
  {
    std::lock_guard lock(messages_mutex_);
    messages_.push_back(std::move(entry));
  }
  if (!messages_pending_.exchange(true)) emit messagesAdded();
}

void RunEngine::notifyRunChanged() {
  if (!change_pending_.exchange(true)) emit runChanged();
}

}  // namespace busboy
