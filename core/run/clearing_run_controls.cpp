// The clearing run's controls and reads: called from any thread (the console's, a test's), each
// takes the run's lock, checks the state and leaves a request the engine's thread acts on.
#include "run/clearing_run.h"

namespace busboy {

Result<void> ClearingRun::refuse(const char* control, const std::string& why) const {
  return Result<void>::refused(std::string(control) + ": " + why);
}

Result<void> ClearingRun::next() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok = controlAllowed(RunControl::Next, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  go_ = Go::Stepped;
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::approve() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok =
          controlAllowed(RunControl::Approve, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  go_ = Go::Approved;
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::skip() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok = controlAllowed(RunControl::Skip, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  go_ = Go::Skip;
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::pause() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok =
          controlAllowed(RunControl::Pause, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  pause_requested_ = true;
  resume_requested_ = false;
  if (machine_.state() == RunState::Executing)
    control_.pause();  // the arm decelerates and holds now
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::resume() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok =
          controlAllowed(RunControl::Resume, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  pause_requested_ = false;
  resume_requested_ = true;
  control_.resume();
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::abort() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok =
          controlAllowed(RunControl::Abort, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  abort_requested_ = true;
  control_.abort();  // the command in progress is cancelled within one control period
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::acknowledge() {
  std::lock_guard lock(mutex_);
  if (Result<void> ok =
          controlAllowed(RunControl::Acknowledge, machine_.state(), mode_, pause_requested_);
      !ok)
    return ok;
  ack_requested_ = true;
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::setMode(RunMode mode) {
  std::lock_guard lock(mutex_);
  if (isFinal(machine_.state()))
    return refuse("mode", "the run is " + std::string(toString(machine_.state())));
  mode_ = mode;
  changed_.notify_all();
  return Result<void>::success();
}

Result<void> ClearingRun::setSpeedFraction(double fraction) {
  Arm* arm = cell_.arm();
  if (!arm) return refuse("speed", "this cell has no arm to slow down");
  if (const DeviceResult r = arm->setSpeedFraction(fraction); !r) return refuse("speed", r.message);
  return Result<void>::success();
}

RunState ClearingRun::state() const {
  std::lock_guard lock(mutex_);
  return machine_.state();
}

RunMode ClearingRun::mode() const {
  std::lock_guard lock(mutex_);
  return mode_;
}

RunSnapshot ClearingRun::snapshotLocked() const {
  RunSnapshot s = snapshot_;
  s.state = machine_.state();
  s.mode = mode_;
  s.pause_pending = pause_requested_;
  // Live elapsed time: started_ is written before the first transition, which this lock orders.
  if (s.state != RunState::Idle && !isFinal(s.state)) {
    s.metrics.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }
  return s;
}

RunSnapshot ClearingRun::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshotLocked();
}

bool ClearingRun::waitUntil(const std::function<bool(const RunSnapshot&)>& done,
                            std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return done(snapshotLocked()); });
}

bool ClearingRun::abortRequested() const {
  std::lock_guard lock(mutex_);
  return abort_requested_;
}

}  // namespace busboy
