// ConsolidatePolicy ("consolidate"): the paper's future work, pull and stack combined. At every
// decision it plans the whole clearing of the observed table with the consolidate planner
// (planning/clearing_planner.h) and executes the plan's first step, so a failed stack or a
// perception surprise is absorbed by the next plan rather than breaking this one. It uses
// single and multi-object grasps, pull-grasps, stack-grasps, stack-grasps whose grasp takes a
// neighbouring stack too, and trips of two actions (a bare stack or a bare pull first), over
// the nearest build_partners stacks (planning/trip_candidates.h).
#pragma once

#include "planning/action_cost.h"
#include "planning/clearing_planner.h"
#include "planning/policy.h"

namespace busboy {

class ConsolidatePolicy final : public Policy {
 public:
  // `cost` must outlive the policy; it is shared across threads, so it must be thread-safe.
  ConsolidatePolicy(const PlanningModel& model, const ActionCost& cost, PlannerOptions options = {})
      : model_(model), cost_(cost), options_(options) {}
  std::string_view name() const override { return "consolidate"; }
  // With choices excluded: the cheapest of the first trips left, each followed by the best plan
  // of what it leaves (over the kExcludedAlternatives cheapest first trips).
  std::optional<Decision> propose(const TableState& observed, Rng& rng,
                                  const Exclusions& excluded) const override;
  // The whole remaining plan from `observed`, as decide() would execute it step by step.
  std::optional<Plan> plan(const TableState& observed) const override {
    return planClearing(observed, model_, cost_, options_);
  }

  static constexpr std::size_t kExcludedAlternatives = 12;

 private:
  std::optional<Decision> decideFromPlan(Plan whole) const;

  const PlanningModel& model_;
  const ActionCost& cost_;
  PlannerOptions options_;
};

}  // namespace busboy
