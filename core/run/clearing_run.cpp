#include "run/clearing_run.h"

#include <algorithm>

#include "common/check.h"
#include "common/log.h"
#include "planning/rules.h"

namespace busboy {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ClearingRun::ClearingRun(Cell& cell, const Policy& policy, RunSettings settings)
    : cell_(cell),
      policy_(policy),
      settings_(settings),
      rng_(mixSeed(settings.seed, "policy")),
      mode_(settings.mode) {
  BUSBOY_CHECK(settings.actions_per_item > 0 && settings.min_actions > 0,
               "a run needs a positive action limit");
}

void ClearingRun::addObserver(RunObserver& observer) {
  BUSBOY_CHECK(!ran_, "observers are added before the run starts");
  observers_.push_back(&observer);
}

void ClearingRun::transition(RunState to, std::string why) {
  RunTransition t;
  {
    std::lock_guard lock(mutex_);
    t = machine_.to(to, std::move(why));
    if (to != RunState::Executing && to != RunState::Paused) snapshot_.step.reset();
  }
  changed_.notify_all();
  for (RunObserver* o : observers_) o->transitioned(t);
}

bool ClearingRun::holdPaused() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return resume_requested_ || abort_requested_; });
  resume_requested_ = false;
  pause_requested_ = false;
  return !abort_requested_;
}

bool ClearingRun::checkpoint(RunState next, const char* why) {
  bool pause_now;
  {
    std::lock_guard lock(mutex_);
    if (abort_requested_) return false;
    pause_now = pause_requested_;
  }
  if (pause_now) {
    transition(RunState::Paused, "paused by the operator");
    if (!holdPaused()) return false;
  }
  transition(next, why);
  return true;
}

bool ClearingRun::faulted(const std::string& message) {
  log(LogLevel::Error, "run faulted: " + message);
  {
    std::lock_guard lock(mutex_);
    snapshot_.fault = message;
    ack_requested_ = false;
  }
  transition(RunState::Faulted, message);
  if (settings_.faults == FaultHandling::EndRun) {
    metrics_.fault = message;
    return false;
  }
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return ack_requested_ || abort_requested_; });
      if (abort_requested_) return false;
      ack_requested_ = false;
    }
    // Acknowledged: clear what the devices can clear; a cause that remains keeps the fault.
    std::optional<std::string> remains;
    const auto reset = [&](const char* device, DeviceResult r) {
      if (!r && !remains) remains = std::string(device) + ": " + r.message;
    };
    if (Arm* arm = cell_.arm()) reset("arm", arm->resetFault());
    if (Gripper* gripper = cell_.gripper()) reset("gripper", gripper->resetFault());
    if (Camera* camera = cell_.camera()) reset("camera", camera->resetFault());
    if (!remains) break;
    log(LogLevel::Error, "the fault remains: " + *remains);
    {
      std::lock_guard lock(mutex_);
      snapshot_.fault = message + "; still: " + *remains;
    }
    changed_.notify_all();
  }
  {
    std::lock_guard lock(mutex_);
    snapshot_.fault.reset();
    control_.reset();
    pause_requested_ = false;
    resume_requested_ = false;
  }
  transition(RunState::Paused, "fault acknowledged");
  if (!holdPaused()) return false;
  transition(RunState::Perceiving, "resumed after a fault");
  return true;
}

std::optional<ClearingRun::Offer> ClearingRun::decide(const TableState& observed) {
  std::optional<Decision> decision = policy_.propose(observed, rng_, exclusions_);
  if (!decision && !exclusions_.empty()) {
    log(LogLevel::Warning, "every action the policy would take was skipped; offering them again");
    exclusions_ = Exclusions{};
    decision = policy_.propose(observed, rng_, exclusions_);
  }
  BUSBOY_CHECK(decision.has_value(),
               "policy '" + std::string(policy_.name()) + "' has no action for a table with items");
  if (settings_.rules) {
    const Result<void> allowed = isAllowed(decision->action, observed, *settings_.rules);
    BUSBOY_CHECK(allowed.ok(), "policy '" + std::string(policy_.name()) +
                                   "' proposed a forbidden action: " + describe(decision->action) +
                                   ": " + allowed.reason);
  }
  Offer offer{std::move(*decision), std::nullopt};
  if (settings_.predictor) {
    if (const Result<ActionEstimate> e =
            settings_.predictor->estimate(offer.decision.action, observed)) {
      offer.predicted_s = e->seconds;
    }
  }
  if (settings_.publish) {
    if (!offer.decision.plan) {
      if (std::optional<Plan> plan = policy_.plan(observed))
        offer.decision.plan = std::make_shared<const Plan>(std::move(*plan));
    }
    std::lock_guard lock(mutex_);
    snapshot_.offered = offer.decision;
    snapshot_.predicted_s = offer.predicted_s;
  }
  for (RunObserver* o : observers_) o->decided(offer.decision, offer.predicted_s);
  return offer;
}

std::optional<ClearingRun::Go> ClearingRun::awaitOperator() {
  for (;;) {
    Go go;
    bool pause_now;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] {
        return go_ != Go::None || pause_requested_ || abort_requested_ || mode_ == RunMode::Auto;
      });
      if (abort_requested_) return std::nullopt;
      go = mode_ == RunMode::Auto && go_ == Go::None ? Go::Approved : go_;
      pause_now = go_ == Go::None && pause_requested_;
      go_ = Go::None;
    }
    if (!pause_now) return go;
    transition(RunState::Paused, "paused by the operator");
    if (!holdPaused()) return std::nullopt;
    transition(RunState::AwaitingOperator, "resumed");
  }
}

RunMetrics ClearingRun::finish(RunState final_state, std::string why) {
  metrics_.finish(cell_.itemsOnTable());
  metrics_.elapsed_s = secondsSince(started_);
  if (metrics_.left_on_table > 0 && final_state == RunState::Done) {
    log(LogLevel::Warning, "run " + std::to_string(settings_.seed) + " (" + metrics_.policy +
                               "): " + std::to_string(metrics_.left_on_table) +
                               " item(s) left after " + std::to_string(metrics_.actions) +
                               " actions");
  }
  {
    std::lock_guard lock(mutex_);
    snapshot_.metrics = metrics_;
  }
  transition(final_state, std::move(why));
  return metrics_;
}

RunMetrics ClearingRun::run() {
  BUSBOY_CHECK(!ran_, "a clearing run runs once");
  ran_ = true;
  started_ = std::chrono::steady_clock::now();
  metrics_.policy = std::string(policy_.name());
  metrics_.seed = settings_.seed;
  metrics_.items = cell_.itemsOnTable();
  const int max_actions =
      std::max(settings_.min_actions, settings_.actions_per_item * metrics_.items);
  if (abortRequested()) return finish(RunState::Aborted, "aborted before it started");
  transition(RunState::Perceiving, "started");
  for (;;) {
    // Perceiving
    Perception seen = cell_.perceive();
    if (!seen.sighting) {
      const std::string where =
          " (perceiving before action " + std::to_string(metrics_.actions + 1) + ")";
      if (!faulted(seen.fault->describe() + where))
        return finish(RunState::Aborted, "ended on a fault");
      continue;
    }
    for (RunObserver* o : observers_) o->perceived(*seen.sighting);
    // Batch runs keep no snapshot: the state moves out of the sighting instead of being copied.
    const TableState observed =
        settings_.publish ? seen.sighting->table : std::move(seen.sighting->table);
    if (settings_.publish) {
      std::lock_guard lock(mutex_);
      snapshot_.sighting = std::make_shared<const Sighting>(std::move(*seen.sighting));
    }
    if (observed.empty()) return finish(RunState::Done, "the table is clear");
    if (metrics_.actions >= max_actions)
      return finish(RunState::Done, "the action limit is reached");
    if (!checkpoint(RunState::Deciding, "deciding"))
      return finish(RunState::Aborted, "aborted by the operator");

    // Deciding, and awaiting the operator where the mode asks for it
    std::optional<Offer> offer;
    DecidedBy how = DecidedBy::Auto;
    for (;;) {
      offer = decide(observed);
      {
        std::lock_guard lock(mutex_);
        control_.reset();
      }
      if (mode() == RunMode::Auto) break;
      if (!checkpoint(RunState::AwaitingOperator, "awaiting the operator")) {
        return finish(RunState::Aborted, "aborted by the operator");
      }
      const std::optional<Go> go = awaitOperator();
      if (!go) return finish(RunState::Aborted, "aborted by the operator");
      if (*go != Go::Skip) {
        how = *go == Go::Stepped        ? DecidedBy::Stepped
              : mode() == RunMode::Auto ? DecidedBy::Auto
                                        : DecidedBy::Approved;
        break;
      }
      metrics_.skipped.push_back(SkippedAction{metrics_.actions, offer->decision});
      if (settings_.publish) {
        std::lock_guard lock(mutex_);
        snapshot_.metrics = metrics_;
      }
      for (RunObserver* o : observers_) o->skipped(metrics_.skipped.back());
      exclusions_.add(offer->decision.action);
      log(LogLevel::Info, "skipped: " + describe(offer->decision.action));
      transition(RunState::Deciding, "skipped by the operator");
    }
    if (!checkpoint(RunState::Executing, "executing"))
      return finish(RunState::Aborted, "aborted by the operator");

    // Executing
    const int index = metrics_.actions;
    const StepCallback on_step = [&](const StepProgress& p) {
      if (settings_.publish) {
        {
          std::lock_guard lock(mutex_);
          snapshot_.step = p.step->label;
        }
        changed_.notify_all();
      }
      for (RunObserver* o : observers_) o->stepped(index, p);
    };
    const HoldCallback on_hold = [&](bool held) {
      if (held) {
        transition(RunState::Paused, "paused mid-action: the arm holds");
      } else {
        {
          std::lock_guard lock(mutex_);
          pause_requested_ = false;
          resume_requested_ = false;
        }
        transition(RunState::Executing, "resumed");
      }
    };
    CellActionResult done =
        cell_.execute(offer->decision.action, observed, control_, on_step, on_hold);
    metrics_.add(done.effects, done.seconds);
    // The record, built once: kept (states included) when recorded, else shown to observers only.
    std::optional<ActionRecord> record;
    if (settings_.record_actions || !observers_.empty()) {
      record = ActionRecord{index,
                            offer->decision,
                            how,
                            settings_.record_actions ? observed : TableState(observed.table()),
                            offer->predicted_s,
                            done.seconds,
                            done.execution,
                            done.effects};
      if (settings_.record_actions) {
        // Observers still read it below; without any, it moves into the records.
        if (observers_.empty()) {
          metrics_.records.push_back(std::move(*record));
        } else {
          metrics_.records.push_back(*record);
        }
      }
    }
    if (settings_.publish) {
      std::lock_guard lock(mutex_);
      snapshot_.metrics = metrics_;
    }
    for (RunObserver* o : observers_) o->actionEnded(*record, metrics_);
    exclusions_ = Exclusions{};
    const ExecutionStatus status = done.execution.status;
    if (status == ExecutionStatus::Cancelled)
      return finish(RunState::Aborted, "aborted during action " + std::to_string(index + 1));
    if (status == ExecutionStatus::Aborted || status == ExecutionStatus::TimedOut) {
      const std::string message =
          (done.execution.fault ? done.execution.fault->describe() : done.execution.message) +
          " (action " + std::to_string(index + 1) + ", step '" + done.execution.step + "')";
      if (!faulted(message)) return finish(RunState::Aborted, "ended on a fault");
      continue;
    }
    if (status == ExecutionStatus::Failed)
      log(LogLevel::Warning, "action " + std::to_string(index + 1) + ": " + done.execution.message);
    if (abortRequested()) return finish(RunState::Aborted, "aborted by the operator");
    transition(RunState::Perceiving, "perceiving");
  }
}

}  // namespace busboy
