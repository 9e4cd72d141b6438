// The operator's hold on an action while it executes: pause (the arm decelerates and holds; on
// resume the interrupted step is sent again and the action finishes as planned) and abort (the
// command in progress is cancelled and the action ends there). Every method is safe from any
// thread; the executor's thread waits in beginCommand while the action is paused.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>

namespace busboy {

class ExecutionControl {
 public:
  // One device command's hold: its stop token, requested by pause and abort.
  struct Command {
    std::stop_token token;
    unsigned pauses = 0;  // pauses so far when the command began
  };

  ExecutionControl() = default;
  ExecutionControl(const ExecutionControl&) = delete;
  ExecutionControl& operator=(const ExecutionControl&) = delete;
  ExecutionControl(ExecutionControl&&) = delete;
  ExecutionControl& operator=(ExecutionControl&&) = delete;
  ~ExecutionControl() = default;

  void pause();
  void resume();
  void abort();
  bool paused() const;
  bool aborted() const;
  // Clears a pause and an abort for the next action.
  void reset();

  // Before each command: waits while paused (calling on_hold(true) before the wait and
  // on_hold(false) after it), then the new command's token; nullopt once aborted.
  std::optional<Command> beginCommand(const std::function<void(bool held)>& on_hold = {});
  // Whether the command was cancelled by a pause since it began (then it is to be sent again).
  bool pausedSince(const Command& command) const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool paused_ = false;
  bool aborted_ = false;
  unsigned pauses_ = 0;
  std::stop_source current_;
};

}  // namespace busboy
