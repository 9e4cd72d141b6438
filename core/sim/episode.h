// One episode: a scene cleared by a policy, action by action, re-perceiving after each one as the
// paper does (UpdateStateFromImage). The observer decides what the policy sees: the ground truth,
// or the perceived state of a rendered frame (twin/perceiving_observer.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/table_state.h"
#include "planning/policy.h"
#include "sim/outcome_simulator.h"
#include "sim/time_model.h"

namespace busboy {

// What the policy gets to see of the world, and how its decisions, made in those terms, reach the
// world. One observer serves one episode (a perceiving one keeps the items' ids from frame to
// frame).
class StateObserver {
 public:
  StateObserver() = default;
  StateObserver(const StateObserver&) = delete;
  StateObserver& operator=(const StateObserver&) = delete;
  StateObserver(StateObserver&&) = delete;
  StateObserver& operator=(StateObserver&&) = delete;
  virtual ~StateObserver() = default;
  // What the policy gets to see of the true state.
  virtual TableState observe(const TableState& truth, Rng& rng) = 0;
  // The decided action with the items it names as the true items they are (the ones the gripper
  // meets); nullopt when it names something that is not there, which then fails without effect.
  virtual std::optional<Action> ground(const Action& decided, const TableState& /*truth*/) { return decided; }
  // Told after every action, so the next observation can be tracked from what was planned.
  virtual void acted(const Action& /*decided*/, const TableState& /*observed*/) {}
};

class GroundTruthObserver final : public StateObserver {
 public:
  TableState observe(const TableState& truth, Rng&) override { return truth; }
};

// Carries out a decided action in the world and says how long it took, seconds. The plain runner
// asks a time model; the device runner drives the devices through the executor.
class ActionRunner {
 public:
  ActionRunner() = default;
  ActionRunner(const ActionRunner&) = delete;
  ActionRunner& operator=(const ActionRunner&) = delete;
  ActionRunner(ActionRunner&&) = delete;
  ActionRunner& operator=(ActionRunner&&) = delete;
  virtual ~ActionRunner() = default;
  // Throws std::runtime_error when the action cannot be carried out (a device fault).
  virtual double run(const Action& action, const TableState& planned_in) = 0;
};

class TimedRunner final : public ActionRunner {
 public:
  explicit TimedRunner(const TimeModel& time_model) : time_model_(time_model) {}
  double run(const Action& action, const TableState& planned_in) override {
    return time_model_.seconds(action, planned_in);
  }

 private:
  const TimeModel& time_model_;
};

struct EpisodeOptions {
  // The episode stops after max(min_actions, actions_per_item * items) actions; whatever is
  // still on the table then counts as failures.
  int actions_per_item = 3;
  int min_actions = 10;
  // Check every decision against the rules (a forbidden action is a bug: InternalError).
  bool check_rules = true;
  // Keep the per-action records (states included); batch evaluation turns this off.
  bool record_actions = true;
};

struct ActionRecord {
  Decision decision;
  StepOutcome outcome;
  double seconds = 0.0;
};

struct EpisodeResult {
  std::string policy;
  std::uint64_t seed = 0;
  int items = 0;          // on the table at the start
  int actions = 0;
  int trips = 0;          // visits to the bin
  int binned = 0;         // items that reached the bin
  int dropped = 0;        // items lost off the workspace
  int left_on_table = 0;  // items still there when the episode stopped
  int failures = 0;       // dropped + left_on_table: items that did not reach the bin
  bool cleared = false;   // every item reached the bin
  double time_s = 0.0;
  double opt = 0.0;       // objects per trip: binned / trips
  std::vector<ActionRecord> records;
};

// observer: nullptr for the ground truth.
EpisodeResult runEpisode(const TableState& scene, const Policy& policy,
                         const OutcomeSimulator& simulator, ActionRunner& runner,
                         std::uint64_t seed, const EpisodeOptions& options = {},
                         StateObserver* observer = nullptr);
// The same with the action times from a time model.
EpisodeResult runEpisode(const TableState& scene, const Policy& policy,
                         const OutcomeSimulator& simulator, const TimeModel& time_model,
                         std::uint64_t seed, const EpisodeOptions& options = {},
                         StateObserver* observer = nullptr);

}  // namespace busboy
