// What a clearing run did, action by action and in total: the one record the console shows,
// the run log stores and busboy-eval summarises. Times in seconds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "execution/action_executor.h"
#include "model/table_state.h"
#include "planning/policy.h"

namespace busboy {

// How an action came to be executed (or not).
enum class DecidedBy { Auto, Stepped, Approved, Skipped };
std::string_view toString(DecidedBy how);

// What an action did to the table, as the cell knows it.
struct ActionEffects {
  int trips = 0;                     // visits to the bin
  std::vector<std::string> binned;   // items carried into the bin
  std::vector<std::string> dropped;  // items lost off the workspace
  std::vector<std::string> events;   // what went wrong, one line each
  // The simulated world's true state after the action, where the cell is simulated.
  std::optional<TableState> world_after;
};

struct ActionRecord {
  int index = 0;  // 0-based, in the order executed
  Decision decision;
  DecidedBy how = DecidedBy::Auto;
  TableState observed;                // the state it was decided in (empty unless recorded)
  std::optional<double> predicted_s;  // from the run's predictor, when it has one
  double measured_s = 0.0;            // what the cell says it took
  ExecutionResult execution;
  ActionEffects effects;
};

// An action the operator skipped: offered at `index`, not executed.
struct SkippedAction {
  int index = 0;
  Decision decision;
};

struct RunMetrics {
  std::string policy;
  std::uint64_t seed = 0;
  int items = 0;                     // on the table at the start
  int actions = 0;                   // executed (or begun)
  int trips = 0;                     // visits to the bin
  int binned = 0;                    // items that reached the bin
  int dropped = 0;                   // items lost off the workspace
  int left_on_table = 0;             // items still there when the run ended
  int failures = 0;                  // dropped + left_on_table: items that did not reach the bin
  bool cleared = false;              // every item reached the bin
  double time_s = 0.0;               // the actions' measured time
  double elapsed_s = 0.0;            // wall-clock time from start to end, pauses and waits included
  double opt = 0.0;                  // objects per trip: binned / trips
  std::optional<std::string> fault;  // what ended a run that ended on a fault
  std::vector<ActionRecord> records;  // when recorded
  std::vector<SkippedAction> skipped;

  // Counts one action's effects and time in.
  void add(const ActionEffects& effects, double seconds);
  // Sets left, failures, cleared and OpT from `left` items still on the table.
  void finish(int left);
};

}  // namespace busboy
