// "Before choosing": what each policy would do with the table as perceived now, each simulated
// to the end from that state with noise off on the time model, side by side, so the operator
// sees what a choice is worth. Qt-free and synchronous; the console runs it off its GUI thread.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planning/planning_model.h"
#include "sim/time_model.h"

namespace busboy {

struct PolicyPreview {
  std::string policy;
  double time_s = 0.0;  // predicted time to clear, seconds
  int actions = 0;
  int trips = 0;
  double opt = 0.0;  // objects per trip
  bool cleared = false;
};

// One row per policy, in the order given. `time_model` times the actions and is what
// consolidate minimises (with `drop_penalty_s` per dropped item, s). An empty table gives rows of
// nothing to do. Throws std::invalid_argument for an unknown policy name.
std::vector<PolicyPreview> previewPolicies(const TableState& perceived,
                                           std::span<const std::string_view> policies,
                                           const TimeModel& time_model, const PlanningModel& model,
                                           std::uint64_t seed, double drop_penalty_s = 60.0);

}  // namespace busboy
