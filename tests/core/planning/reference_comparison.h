// One table checked against the tests' exhaustive search (exhaustive_reference.h), as the
// shard tests, the chain tests and the optimum_scan tool all check it: the least time over every
// action sequence, findOptimum's plans, and one run of the consolidate policy with noise off;
// all with the simple time model.
#pragma once

#include <cstddef>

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
};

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
