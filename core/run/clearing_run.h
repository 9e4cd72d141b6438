// The clearing run an operator drives: perceive -> decide -> (wait for the operator) -> execute
// -> record, repeated until the table is clear, the operator aborts, or a fault stops it. One
// engine for the console, the real robot and busboy-eval (which runs it in Auto mode), so they
// cannot disagree.
//
// Threading: run() is called on the engine's own thread and returns when the run is over. The
// controls (next, approve, skip, pause, resume, abort, acknowledge, setMode, setSpeedFraction)
// and snapshot() are safe from any thread at any time; a control the present state does not
// allow is refused with the state named. Observers are called on the engine's thread; they
// must not block (a console forwards to its GUI thread through a queued signal).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "planning/action_cost.h"
#include "planning/policy.h"
#include "run/cell.h"
#include "run/run_metrics.h"
#include "run/run_state.h"

namespace busboy {

// What the run does when a device faults: wait for the operator's acknowledge (the console), or
// end the run at once with the fault in its metrics (batch evaluation, which has no operator).
enum class FaultHandling { WaitForOperator, EndRun };

struct RunSettings {
  RunMode mode = RunMode::Auto;
  std::uint64_t seed = 1;  // of the policy's generator (mixSeed(seed, "policy"))
  // The run stops after max(min_actions, actions_per_item * items) actions; what is still on the
  // table then counts as failures.
  int actions_per_item = 3;
  int min_actions = 10;
  // Check every decision against these rules (a forbidden action is a bug: InternalError).
  const PlanningModel* rules = nullptr;
  // Predicts each action's time before it runs (predicted against measured).
  const ActionCost* predictor = nullptr;
  bool record_actions = true;  // keep every action's record (states included)
  bool publish = true;         // keep the snapshot (decision, plan, frame) for a console
  FaultHandling faults = FaultHandling::WaitForOperator;
};

// Called on the engine's thread.
class RunObserver {
 public:
  RunObserver() = default;
  RunObserver(const RunObserver&) = delete;
  RunObserver& operator=(const RunObserver&) = delete;
  RunObserver(RunObserver&&) = delete;
  RunObserver& operator=(RunObserver&&) = delete;
  virtual ~RunObserver() = default;

  virtual void transitioned(const RunTransition& /*t*/) {}
  virtual void perceived(const Sighting& /*s*/) {}
  virtual void decided(const Decision& /*d*/, std::optional<double> /*predicted_s*/) {}
  virtual void stepped(int /*action*/, const StepProgress& /*p*/) {}
  virtual void skipped(const SkippedAction& /*skipped*/) {}
  virtual void actionEnded(const ActionRecord& /*record*/, const RunMetrics& /*so_far*/) {}
};

// What a console shows, taken at one instant.
struct RunSnapshot {
  RunState state = RunState::Idle;
  RunMode mode = RunMode::Auto;
  bool pause_pending = false;       // a pause was asked for and is not yet taken
  std::optional<Decision> offered;  // the decision on offer or executing
  std::optional<double> predicted_s;
  std::shared_ptr<const Sighting> sighting;  // the latest look at the table
  RunMetrics metrics;                        // so far
  std::optional<std::string> fault;          // while Faulted: what happened
  std::optional<std::string> step;           // while executing: the step in progress
};

class ClearingRun {
 public:
  // The cell and the policy must outlive the run.
  ClearingRun(Cell& cell, const Policy& policy, RunSettings settings);
  ClearingRun(const ClearingRun&) = delete;
  ClearingRun& operator=(const ClearingRun&) = delete;
  ClearingRun(ClearingRun&&) = delete;
  ClearingRun& operator=(ClearingRun&&) = delete;
  ~ClearingRun() = default;

  // Before run(); the observer must outlive the run.
  void addObserver(RunObserver& observer);
  // Runs from Idle to Done or Aborted (once; InternalError when called again).
  RunMetrics run();

  Result<void> next();     // Step mode, awaiting the operator: execute the action on offer
  Result<void> approve();  // Approve mode, awaiting the operator: execute it
  Result<void> skip();     // Approve mode, awaiting the operator: ask for another action
  Result<void> pause();    // at once while executing (the arm holds), else before the next stage
  Result<void> resume();
  Result<void> abort();
  Result<void> acknowledge();  // Faulted: the operator has seen the fault; the run pauses
  Result<void> setMode(RunMode mode);
  Result<void> setSpeedFraction(double fraction);

  RunState state() const;
  RunMode mode() const;
  RunSnapshot snapshot() const;
  // Waits (at most `timeout`) until `done` holds of the snapshot; whether it does. `done` runs
  // under the run's lock: it must not call the run.
  bool waitUntil(const std::function<bool(const RunSnapshot&)>& done,
                 std::chrono::milliseconds timeout) const;

 private:
  enum class Go { None, Stepped, Approved, Skip };
  struct Offer {
    Decision decision;
    std::optional<double> predicted_s;
  };

  void transition(RunState to, std::string why);
  // Moves on to `next`, first holding in Paused if a pause was asked for; false once aborted.
  bool checkpoint(RunState next, const char* why);
  // In Paused: waits for resume (true) or abort (false).
  bool holdPaused();
  // A device fault: Faulted until acknowledged and resumed (true, now Perceiving) or aborted.
  bool faulted(const std::string& message);
  std::optional<Offer> decide(const TableState& observed);
  // Awaiting the operator: how the action on offer was let through; nullopt once aborted.
  std::optional<Go> awaitOperator();
  RunMetrics finish(RunState final_state, std::string why);
  Result<void> refuse(const char* control, const std::string& why) const;
  RunSnapshot snapshotLocked() const;
  bool abortRequested() const;

  Cell& cell_;
  const Policy& policy_;
  const RunSettings settings_;
  std::vector<RunObserver*> observers_;
  Rng rng_;
  ExecutionControl control_;
  Exclusions exclusions_;
  std::chrono::steady_clock::time_point started_{};
  bool ran_ = false;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  RunStateMachine machine_;  // guarded by mutex_, changed only on the engine's thread
  RunMode mode_;
  Go go_ = Go::None;
  bool pause_requested_ = false;
  bool resume_requested_ = false;
  bool abort_requested_ = false;
  bool ack_requested_ = false;
  RunSnapshot snapshot_;  // the published part, without state and mode
  RunMetrics metrics_;    // the engine thread's own; copied into snapshot_ when published
};

}  // namespace busboy
