// What the console shows of a run, worked out without Qt: which buttons are enabled, the state
// line, the fault banner, the action on offer in words, the remaining plan, the metrics and the
// timeline. The widgets only show this (MoveIt's setup screens: logic here, a thin widget there),
// so everything an operator sees is tested without a window.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run/clearing_run.h"

namespace busboy {

struct ButtonStates {
  bool start = false;  // a new run: when none is going on
  bool next = false;
  bool approve = false;
  bool skip = false;
  bool pause_resume = false;
  std::string pause_resume_label = "Pause";  // or "Resume"
  bool abort = false;
  bool acknowledge = false;
};

struct PlanRow {
  int number = 0;           // 1 is the action on offer
  std::string action;       // describe(action)
  std::string kind;         // actionName(action)
  double expected_s = 0.0;  // the step's expected seconds
  int binned = 0;           // items it takes to the bin
};

struct TimelineRow {
  int number = 0;  // 1-based
  std::string kind;
  std::string decided_by;
  std::optional<double> predicted_s;
  double measured_s = 0.0;
  std::string outcome;  // "succeeded", "empty grasp", "cancelled", ...
};

// The Run panel's figures, live while the run goes on.
struct RunFigures {
  double elapsed_s = 0.0;  // wall clock since the start, pauses included
  double time_s = 0.0;     // the actions' measured time (what busboy-eval reports)
  int actions = 0;
  int trips = 0;
  int binned = 0;
  double opt = 0.0;  // objects per trip so far
  int dropped = 0;
  int failures = 0;  // dropped, and at the end what was left
  int left = 0;      // on the table: as last perceived while running, as counted at the end
};

struct RunPresentation {
  ButtonStates buttons;
  std::string state_line;                     // e.g. "Executing action 3: descend"
  std::optional<std::string> banner;          // while Faulted: what happened and what to do
  std::string offered_title = "Next action";  // what the action shown is: on offer, or replayed
  std::string offered;                        // the action on offer, in words; empty when none
  std::string reason;
  std::string predicted;      // "predicted 12.3 s", or empty
  std::vector<PlanRow> plan;  // the remaining plan, where the policy has one
  std::string plan_summary;   // "6 steps, 3 trips, 54.4 s expected (optimal)"
  std::string metrics_line;   // "elapsed 1:02, 4 actions, 2 trips, 5 binned, OpT 2.50, ..."
  RunFigures figures;
  std::vector<TimelineRow> timeline;
};

// `run`: the snapshot of the run on show, or nullopt before the first run.
RunPresentation present(const std::optional<RunSnapshot>& run);

// "1:02" for 62 s; "1:02:03" past an hour.
std::string formatDuration(double seconds);

}  // namespace busboy
