// One table checked against the tests' exhaustive search (exhaustive_reference.h), as the
// shard tests, the chain tests and the optimum_scan tool all check it: the least time over every
// action sequence, findOptimum's plans, and one run of the consolidate policy with noise off;
// all with the simple time model.
#pragma once

#include <cstddef>
#include <string>
#include <variant>

#include "exhaustive_reference.h"
#include "planning/clearing_planner.h"
#include "planning/consolidate_policy.h"
#include "sim/episode.h"
#include "sim/outcome_simulator.h"

namespace busboy::test {

struct ReferenceComparison {
  ReferenceOptimum reference;
  Optimum optimum;
  RunMetrics consolidate;  // noise off, without the action records
  // The first step of findOptimum's plans that the rules refuse where the plan puts it, with
  // why, or what a plan leaves on the table (firstRefusedStep); empty when neither.
  std::string optimum_refused;
};

// The first step of `plan` that the rules refuse in the state the steps before it leave from
// `table`, described with the rules' reason, or what the plan leaves on the table; empty when
// the rules allow every step and the steps clear the table.
std::string firstRefusedStep(const TableState& table, const Plan& plan);

// What keeps a comparison from being exact: findOptimum's plans refused by the rules, or
// findOptimum's fastest plan or consolidate's run above or below the least time by more than
// 1e-6 s, with the figures; empty when neither.
std::string offTheLeastTime(const ReferenceComparison& c);

// The reference plan's action `index` if it is a T, else nullptr (also when the plan is shorter).
template <typename T>
const T* referenceAction(const ReferenceComparison& c, std::size_t index) {
  return index < c.reference.actions.size() ? std::get_if<T>(&c.reference.actions[index]) : nullptr;
}

class ReferenceChecker {
 public:
  ReferenceChecker();
  ReferenceChecker(const ReferenceChecker&) = delete;
  ReferenceChecker& operator=(const ReferenceChecker&) = delete;
  ReferenceChecker(ReferenceChecker&&) = delete;
  ReferenceChecker& operator=(ReferenceChecker&&) = delete;
  ~ReferenceChecker() = default;

  // Throws the exhaustive search's std::runtime_error beyond `max_expanded` states.
  ReferenceComparison compare(const TableState& table, std::size_t max_expanded = 200000) const;

 private:
  OutcomeSimulator simulator_;
  ConsolidatePolicy consolidate_;
};

}  // namespace busboy::test
