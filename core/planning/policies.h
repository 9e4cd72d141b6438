// The three policies of the paper.
//  - RandomPolicy: the baseline. A random item among the tops of all stacks, one single-object
//    grasp, a uniformly random rim point for dishes. Stack-agnostic: a stack goes one item at a
//    time.
//  - PullPolicy (Algorithm 1): a multi-object grasp of two stacks if one is possible now; else a
//    pull-grasp of two stacks if a pull is allowed; else a single-object grasp.
//  - StackPolicy (Algorithm 2): while utensils and bowls remain, a utensil into a bowl and a grasp
//    of that bowl; else a stack-grasp of one existing stack onto another; else a single-object
//    grasp. A Stack is always followed by a Grasp of the result, so a stack combines at most two
//    existing stacks.
// Where the paper leaves a choice open (which pair when several qualify) the policies take the
// closest pair, ties broken by stack order, so decisions are reproducible.
#pragma once

#include "planning/policy.h"

namespace busboy {

class RandomPolicy final : public Policy {
 public:
  explicit RandomPolicy(const PlanningModel& model) : model_(model) {}
  std::string_view name() const override { return "random"; }
  std::optional<Decision> propose(const TableState& observed, Rng& rng,
                                  const Exclusions& excluded) const override;

 private:
  const PlanningModel& model_;
};

class PullPolicy final : public Policy {
 public:
  explicit PullPolicy(const PlanningModel& model) : model_(model) {}
  std::string_view name() const override { return "pull"; }
  std::optional<Decision> propose(const TableState& observed, Rng& rng,
                                  const Exclusions& excluded) const override;

 private:
  const PlanningModel& model_;
};

class StackPolicy final : public Policy {
 public:
  explicit StackPolicy(const PlanningModel& model) : model_(model) {}
  std::string_view name() const override { return "stack"; }
  std::optional<Decision> propose(const TableState& observed, Rng& rng,
                                  const Exclusions& excluded) const override;

 private:
  const PlanningModel& model_;
};

// The fallback of every policy: a single-object grasp of a random stack, taking as much of it
// as the jaws can clamp; of the stacks whose grasp is not excluded (nullopt when none is).
std::optional<Decision> singleGraspOfRandomStack(const TableState& observed, Rng& rng,
                                                 const PlanningModel& model,
                                                 std::string_view policy,
                                                 const Exclusions& excluded = {});

}  // namespace busboy
