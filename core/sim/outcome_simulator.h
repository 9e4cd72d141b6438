// Applies an action to the true table state and says what happened. With NoiseModel::off() the
// result is the nominal outcome the action was planned for (planning/nominal_outcome.h).
#pragma once

#include <string>
#include <vector>

#include "common/rng.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/planning_model.h"
#include "sim/noise_model.h"

namespace busboy {

struct StepOutcome {
  TableState state;                      // the true state after the action
  std::vector<std::string> moved;        // still on the table, at a new place
  std::vector<std::string> binned;       // carried into the bin
  std::vector<std::string> dropped;      // lost off the workspace: each one a failure
  std::vector<std::string> left_behind;  // meant for the bin, still on the table
  int trips = 0;                         // 1 when the arm went to the bin
  std::vector<std::string> events;       // what went wrong, one line each
};

class OutcomeSimulator {
 public:
  OutcomeSimulator(const PlanningModel& model, const NoiseModel& noise);
  OutcomeSimulator(const OutcomeSimulator&) = default;
  OutcomeSimulator& operator=(const OutcomeSimulator&) = delete;
  OutcomeSimulator(OutcomeSimulator&&) = default;
  OutcomeSimulator& operator=(OutcomeSimulator&&) = delete;
  ~OutcomeSimulator() = default;

  // Throws std::invalid_argument when the action names an item that is not in `truth`.
  StepOutcome apply(const TableState& truth, const Action& action, Rng& rng) const;

  const NoiseModel& noise() const { return noise_; }
  const PlanningModel& model() const { return model_; }
  // Probability that a grasp of `stack` from `level` up fails (it slips or drops), from the
  // lip spread the jaws must clamp.
  double graspFailureProbability(const Stack& stack, std::size_t level) const;
  // How far (m) a stacked unit whose lowest item is `moved` may land from the centre of the
  // `target` it is put on and still be funnelled into place.
  double stackPlacementTolerance(const Item& moved, const Item& target) const;

 private:
  void grasp(const Grasp& g, StepOutcome& out, Rng& rng) const;
  void pull(const Pull& p, StepOutcome& out, Rng& rng) const;
  void stack(const StackMove& s, StepOutcome& out, Rng& rng) const;

  const PlanningModel& model_;
  NoiseModel noise_;
};

}  // namespace busboy
