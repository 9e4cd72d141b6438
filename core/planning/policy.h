// Policies decide the next action from the observed table state. A policy is a pure function of
// that state, its own seeded generator and the choices the operator skipped: the console can ask
// "what next?" any number of times without side effects, and the same state and seed give the
// same decision.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/rng.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/clearing_planner.h"
#include "planning/planning_model.h"

namespace busboy {

struct Decision {
  Action action;
  std::string reason;  // one line the console shows next to the action
  // The whole remaining plan the action is the first step of, for a policy that plans one.
  std::shared_ptr<const Plan> plan;
};

// The choices the operator skipped for the present decision (Approve mode's Skip): a policy
// proposes none of them again. Compared by choiceKey, so another rim point of a skipped grasp
// is the same choice.
class Exclusions {
 public:
  void add(const Action& action);
  bool excludes(const Action& action) const;
  bool empty() const { return actions_.empty(); }
  const std::vector<Action>& actions() const { return actions_; }

 private:
  std::vector<Action> actions_;
  std::vector<std::string> keys_;
};

class Policy {
 public:
  Policy() = default;
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;
  Policy(Policy&&) = delete;
  Policy& operator=(Policy&&) = delete;
  virtual ~Policy() = default;

  virtual std::string_view name() const = 0;
  // The next action, none of `excluded`; nullopt when every choice it would make is excluded.
  // `observed` must not be empty (std::invalid_argument otherwise). Each decision makes
  // progress: the paper's policies always end in a grasp; consolidate may also stack one stack
  // onto another (fewer stacks on the table) to grasp the result later.
  virtual std::optional<Decision> propose(const TableState& observed, Rng& rng,
                                          const Exclusions& excluded) const = 0;
  // The whole remaining plan from `observed`, for a policy that has one (consolidate).
  virtual std::optional<Plan> plan(const TableState& /*observed*/) const { return std::nullopt; }

  // The next action with nothing excluded (there always is one).
  Decision decide(const TableState& observed, Rng& rng) const;
};

class ActionCost;

// "random", "pull", "stack", "consolidate"; std::invalid_argument naming the known policies
// otherwise. `cost` (which must outlive the policy) is what consolidate minimises; without one
// it minimises trips (TripCountCost). The paper's policies ignore it.
std::unique_ptr<Policy> makePolicy(std::string_view name,
                                   const PlanningModel& model = defaultPlanningModel(),
                                   const ActionCost* cost = nullptr);
std::span<const std::string_view> policyNames();
// Every policy's precondition: std::invalid_argument when `observed` is empty.
void requireItems(const TableState& observed);

}  // namespace busboy
