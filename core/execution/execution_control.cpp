#include "execution/execution_control.h"

namespace busboy {

void ExecutionControl::pause() {
  const std::lock_guard lock(mutex_);
  if (paused_ || aborted_) return;
  paused_ = true;
  ++pauses_;
  current_.request_stop();
}

void ExecutionControl::resume() {
  {
    const std::lock_guard lock(mutex_);
    paused_ = false;
  }
  changed_.notify_all();
}

void ExecutionControl::abort() {
  {
    const std::lock_guard lock(mutex_);
    aborted_ = true;
    current_.request_stop();
  }
  changed_.notify_all();
}

bool ExecutionControl::paused() const {
  const std::lock_guard lock(mutex_);
  return paused_;
}

bool ExecutionControl::aborted() const {
  const std::lock_guard lock(mutex_);
  return aborted_;
}

void ExecutionControl::reset() {
  const std::lock_guard lock(mutex_);
  if (!paused_ && !aborted_ && !current_.stop_requested()) return;  // nothing to clear
  paused_ = false;
  aborted_ = false;
  current_ = std::stop_source();
}

std::optional<ExecutionControl::Command> ExecutionControl::beginCommand(
    const std::function<void(bool)>& on_hold) {
  std::unique_lock lock(mutex_);
  while (paused_ && !aborted_) {
    lock.unlock();
    if (on_hold) on_hold(true);
    lock.lock();
    changed_.wait(lock, [&] { return !paused_ || aborted_; });
    lock.unlock();
    if (on_hold) on_hold(false);
    lock.lock();
  }
  if (aborted_) return std::nullopt;
  current_ = std::stop_source();
  return Command{current_.get_token(), pauses_};
}

bool ExecutionControl::pausedSince(const Command& command) const {
  const std::lock_guard lock(mutex_);
  return pauses_ != command.pauses && !aborted_;
}

}  // namespace busboy
