#include "run/run_state.h"

#include "common/check.h"

namespace busboy {

std::string_view toString(RunState state) {
  switch (state) {
    case RunState::Idle: return "idle";
    case RunState::Perceiving: return "perceiving";
    case RunState::Deciding: return "deciding";
    case RunState::AwaitingOperator: return "awaiting the operator";
    case RunState::Executing: return "executing";
    case RunState::Paused: return "paused";
    case RunState::Faulted: return "faulted";
    case RunState::Done: return "done";
    case RunState::Aborted: return "aborted";
  }
  return "unknown";
}

std::string_view toString(RunMode mode) {
  switch (mode) {
    case RunMode::Step: return "step";
    case RunMode::Approve: return "approve";
    case RunMode::Auto: return "auto";
  }
  return "unknown";
}

std::optional<RunMode> parseRunMode(std::string_view text) {
  for (const RunMode m : {RunMode::Step, RunMode::Approve, RunMode::Auto}) {
    if (text == toString(m)) return m;
  }
  return std::nullopt;
}

bool isFinal(RunState state) { return state == RunState::Done || state == RunState::Aborted; }

std::string_view toString(RunControl control) {
  switch (control) {
    case RunControl::Next: return "next";
    case RunControl::Approve: return "approve";
    case RunControl::Skip: return "skip";
    case RunControl::Pause: return "pause";
    case RunControl::Resume: return "resume";
    case RunControl::Abort: return "abort";
    case RunControl::Acknowledge: return "acknowledge";
  }
  return "unknown";
}

Result<void> controlAllowed(RunControl control, RunState state, RunMode mode, bool pause_pending) {
  using S = RunState;
  const auto no = [&](const std::string& why) {
    return Result<void>::refused(std::string(toString(control)) + ": " + why);
  };
  const std::string is = "the run is " + std::string(toString(state));
  switch (control) {
    case RunControl::Next:
    case RunControl::Approve:
    case RunControl::Skip: {
      if (state != S::AwaitingOperator) return no(is);
      const RunMode needs = control == RunControl::Next ? RunMode::Step : RunMode::Approve;
      if (mode != needs) return no("the run is in " + std::string(toString(mode)) + " mode");
      return Result<void>::success();
    }
    case RunControl::Pause:
      if (state != S::Perceiving && state != S::Deciding && state != S::AwaitingOperator &&
          state != S::Executing) {
        return no(is);
      }
      if (pause_pending) return no("a pause is already on its way");
      return Result<void>::success();
    case RunControl::Resume:
      if (state != S::Paused && !pause_pending) return no(is);
      return Result<void>::success();
    case RunControl::Abort:
      if (isFinal(state)) return no(is);
      return Result<void>::success();
    case RunControl::Acknowledge:
      if (state != S::Faulted) return no(is + ", not faulted");
      return Result<void>::success();
  }
  return no("unknown control");
}

bool isLegalTransition(RunState from, RunState to) {
  using S = RunState;
  if (isFinal(from) || from == to) return false;
  if (to == S::Aborted) return true;  // the operator may end any run that is not over
  switch (from) {
    case S::Idle: return to == S::Perceiving;
    case S::Perceiving:
      return to == S::Deciding || to == S::Done || to == S::Paused || to == S::Faulted;
    case S::Deciding: return to == S::AwaitingOperator || to == S::Executing || to == S::Paused;
    case S::AwaitingOperator: return to == S::Executing || to == S::Deciding || to == S::Paused;
    case S::Executing: return to == S::Perceiving || to == S::Paused || to == S::Faulted;
    case S::Paused:
      return to == S::Perceiving || to == S::Deciding || to == S::AwaitingOperator ||
             to == S::Executing;
    case S::Faulted: return to == S::Paused;
    case S::Done:
    case S::Aborted: return false;
  }
  return false;
}

RunTransition RunStateMachine::to(RunState next, std::string why) {
  BUSBOY_CHECK(isLegalTransition(state_, next), "illegal run transition from " +
                                                    std::string(toString(state_)) + " to " +
                                                    std::string(toString(next)) + " (" + why + ")");
  RunTransition t{state_, next, std::chrono::steady_clock::now(), std::move(why)};
  state_ = next;
  return t;
}

}  // namespace busboy
