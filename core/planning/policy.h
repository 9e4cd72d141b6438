// Policies decide the next action from the observed table state. A policy is a pure function of
// that state and its own seeded generator: the console can ask "what next?" any number of times
// without side effects, and the same state and seed give the same decision.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/rng.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/planning_model.h"

namespace busboy {

struct Decision {
  Action action;
  std::string reason;  // one line the console shows next to the action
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
  // The next action; `observed` must not be empty (std::invalid_argument otherwise). Each
  // decision makes progress: the paper's policies always end in a grasp; consolidate may also
  // stack one stack onto another (fewer stacks on the table) to grasp the result later.
  virtual Decision decide(const TableState& observed, Rng& rng) const = 0;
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
