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
  // The next action; `observed` must not be empty (std::invalid_argument otherwise). Every
  // action returned ends in a grasp, so each decision makes progress.
  virtual Decision decide(const TableState& observed, Rng& rng) const = 0;
};

// "random", "pull", "stack"; std::invalid_argument naming the known policies otherwise.
std::unique_ptr<Policy> makePolicy(std::string_view name,
                                   const PlanningModel& model = defaultPlanningModel());
std::span<const std::string_view> policyNames();

}  // namespace busboy
