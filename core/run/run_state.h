// The states of a clearing run and the transitions between them. Every transition is explicit
// and checked against one table (isLegalTransition); an illegal one is a bug, reported with both
// states named.
//
//   Idle -> Perceiving -> Deciding -> [AwaitingOperator] -> Executing -> Perceiving ... -> Done
//   Paused: from Perceiving, Deciding, AwaitingOperator or Executing, back to where it was
//   Faulted: a device stopped the run; only acknowledge (-> Paused) or abort leave it
//   Aborted: the operator ended the run (from any state but Done)
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.h"

namespace busboy {

enum class RunState {
  Idle,
  Perceiving,
  Deciding,
  AwaitingOperator,
  Executing,
  Paused,
  Faulted,
  Done,
  Aborted
};
inline constexpr RunState kAllRunStates[] = {
    RunState::Idle,      RunState::Perceiving, RunState::Deciding, RunState::AwaitingOperator,
    RunState::Executing, RunState::Paused,     RunState::Faulted,  RunState::Done,
    RunState::Aborted};

// How actions are let through: Step waits for Next before each action, Approve shows each and
// waits for Approve or Skip, Auto goes on by itself.
enum class RunMode { Step, Approve, Auto };

std::string_view toString(RunState state);
std::string_view toString(RunMode mode);
// "step", "approve", "auto"; nullopt otherwise.
std::optional<RunMode> parseRunMode(std::string_view text);

bool isLegalTransition(RunState from, RunState to);
bool isFinal(RunState state);

// What the operator can do to a run.
enum class RunControl { Next, Approve, Skip, Pause, Resume, Abort, Acknowledge };
inline constexpr RunControl kAllRunControls[] = {
    RunControl::Next,   RunControl::Approve, RunControl::Skip,       RunControl::Pause,
    RunControl::Resume, RunControl::Abort,   RunControl::Acknowledge};
std::string_view toString(RunControl control);  // "next", "approve", ...
// Whether `control` fits a run in `state` and `mode` (`pause_pending`: a pause was asked for and
// not yet taken); refused with the control and the reason, e.g. "next: the run is paused". The
// one rule for the run's controls and for which buttons a console enables.
Result<void> controlAllowed(RunControl control, RunState state, RunMode mode, bool pause_pending);

struct RunTransition {
  RunState from = RunState::Idle;
  RunState to = RunState::Idle;
  std::chrono::steady_clock::time_point at{};
  std::string why;  // what caused it, for the log
};

// The current state and its checked transitions. Not thread-safe: the run guards it.
class RunStateMachine {
 public:
  RunState state() const { return state_; }
  // Throws InternalError naming both states when the table forbids the transition.
  RunTransition to(RunState next, std::string why);

 private:
  RunState state_ = RunState::Idle;
};

}  // namespace busboy
