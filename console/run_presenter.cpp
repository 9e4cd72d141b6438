#include "run_presenter.h"

#include <cmath>

#include "common/format.h"

namespace busboy {
namespace {

bool allowed(RunControl c, const RunSnapshot& s) {
  return controlAllowed(c, s.state, s.mode, s.pause_pending).ok();
}

std::string stateLine(const RunSnapshot& s) {
  const int next_action = s.metrics.actions + 1;
  switch (s.state) {
    case RunState::Idle: return "Ready";
    case RunState::Perceiving: return "Looking at the table";
    case RunState::Deciding: return "Deciding action " + std::to_string(next_action);
    case RunState::AwaitingOperator:
      return s.mode == RunMode::Step
                 ? "Action " + std::to_string(next_action) + " waits for Next"
                 : "Action " + std::to_string(next_action) + " waits for Approve or Skip";
    case RunState::Executing:
      return "Executing action " + std::to_string(next_action) +
             (s.step ? ": " + *s.step : std::string());
    case RunState::Paused:
      return "Paused" + std::string(s.step ? " during " + *s.step : "") + ": Resume goes on";
    case RunState::Faulted: return "Faulted: acknowledge to go on";
    case RunState::Done: return s.metrics.cleared ? "Done: the table is clear" : "Done";
    case RunState::Aborted: return "Aborted";
  }
  return "";
}

std::string outcomeOf(const ActionRecord& r) {
  if (r.execution.empty_grasp) return "empty grasp";
  return std::string(toString(r.execution.status));
}

}  // namespace

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  const long h = total / 3600;
  const long m = (total / 60) % 60;
  const long s = total % 60;
  const auto two = [](long v) { return (v < 10 ? "0" : "") + std::to_string(v); };
  return h > 0 ? std::to_string(h) + ":" + two(m) + ":" + two(s) : std::to_string(m) + ":" + two(s);
}

RunPresentation present(const std::optional<RunSnapshot>& run) {
  RunPresentation p;
  if (!run) {
    p.buttons.start = true;
    p.state_line = "No run yet: choose a policy and press Start";
    return p;
  }
  const RunSnapshot& s = *run;
  ButtonStates& b = p.buttons;
  b.start = isFinal(s.state);
  b.next = allowed(RunControl::Next, s);
  b.approve = allowed(RunControl::Approve, s);
  b.skip = allowed(RunControl::Skip, s);
  const bool can_resume = allowed(RunControl::Resume, s);
  b.pause_resume = can_resume || allowed(RunControl::Pause, s);
  b.pause_resume_label = can_resume ? "Resume" : "Pause";
  b.abort = allowed(RunControl::Abort, s);
  b.acknowledge = allowed(RunControl::Acknowledge, s);
  p.state_line = stateLine(s);
  if (s.state == RunState::Faulted) {
    p.banner = (s.fault ? *s.fault : std::string("a device stopped the run")) +
               ". The run stays paused until you acknowledge.";
  }
  if (s.offered && !isFinal(s.state)) {
    p.offered = describe(s.offered->action);
    p.reason = s.offered->reason;
    if (s.predicted_s) p.predicted = "predicted " + formatSeconds(*s.predicted_s);
    if (const std::shared_ptr<const Plan>& plan = s.offered->plan) {
      for (std::size_t i = 0; i < plan->steps.size(); ++i) {
        const PlanStep& step = plan->steps[i];
        p.plan.push_back(PlanRow{
            static_cast<int>(i) + 1, describe(step.action), std::string(actionName(step.action)),
            step.estimate.expected_seconds, static_cast<int>(step.binned.size())});
      }
      p.plan_summary = std::to_string(plan->steps.size()) + " steps, " +
                       std::to_string(plan->trips) + " trips, " +
                       formatFixed(plan->expected_seconds, 1) + " s expected" +
                       (plan->exact ? " (optimal)" : "");
    }
  }
  const RunMetrics& m = s.metrics;
  RunFigures& f = p.figures;
  f.elapsed_s = m.elapsed_s;
  f.time_s = m.time_s;
  f.actions = m.actions;
  f.trips = m.trips;
  f.binned = m.binned;
  f.opt = m.trips > 0 ? static_cast<double>(m.binned) / m.trips : 0.0;
  f.dropped = m.dropped;
  const bool live = !isFinal(s.state) && s.sighting;
  f.left = live ? static_cast<int>(s.sighting->table.itemCount()) : m.left_on_table;
  f.failures = isFinal(s.state) ? m.failures : m.dropped;
  p.metrics_line = "elapsed " + formatDuration(f.elapsed_s) + ", " + std::to_string(f.actions) +
                   " actions, " + std::to_string(f.trips) + " trips, " + std::to_string(f.binned) +
                   " binned, OpT " + formatFixed(f.opt, 2) + ", " + std::to_string(f.dropped) +
                   " dropped, " + std::to_string(f.left) + " left";
  for (const ActionRecord& r : m.records) {
    p.timeline.push_back(TimelineRow{r.index + 1, std::string(actionName(r.decision.action)),
                                     std::string(toString(r.how)), r.predicted_s, r.measured_s,
                                     outcomeOf(r)});
  }
  return p;
}

}  // namespace busboy
