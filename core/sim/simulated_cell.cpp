#include "sim/simulated_cell.h"

#include <stdexcept>

#include "perception/detection_score.h"

namespace busboy {

SimulatedCell::SimulatedCell(const TableState& scene, const OutcomeSimulator& simulator, std::uint64_t seed,
                             SimulatedCellOptions options)
    : simulator_(simulator), options_(std::move(options)), outcome_rng_(mixSeed(seed, "outcome")), truth_(scene) {
  if (!options_.motion && !options_.time_model) {
    throw std::invalid_argument("a simulated cell needs a motion model (devices) or a time model");
  }
  if (options_.motion) {
    const CellMotion& m = *options_.motion;
    clock_ = std::make_shared<SimulatedClock>(options_.real_time_factor);
    arm_ = std::make_unique<SimulatedArm>(m.robot(), m.home(), clock_, m.limits(), m.checkpointSpacing());
    gripper_ = std::make_unique<SimulatedGripper>(m.gripper().stroke, m.gripper().settle_s, clock_);
    (void)gripper_->activate();
    executor_ = std::make_unique<ActionExecutor>(m, *arm_, *gripper_);
  }
  if (options_.camera) {
    perceiver_ = std::make_unique<TablePerceiver>(*options_.camera, options_.perception);
    if (options_.show) options_.show(truth_);
  }
}

std::string_view SimulatedCell::name() const {
  if (perceiver_) return "simulated cell, perceived through the twin camera";
  return executor_ ? "simulated cell" : "simulated cell, timed by the time model";
}

TableState SimulatedCell::truth() const {
  const std::lock_guard lock(truth_mutex_);
  return truth_;
}

void SimulatedCell::setTruth(const TableState& truth) {
  {
    const std::lock_guard lock(truth_mutex_);
    truth_ = truth;
  }
  if (options_.show) options_.show(truth);
}

int SimulatedCell::itemsOnTable() const {
  const std::lock_guard lock(truth_mutex_);
  return static_cast<int>(truth_.itemCount());
}

Perception SimulatedCell::perceive() {
  if (!perceiver_) {
    const std::lock_guard lock(truth_mutex_);
    return Perception{Sighting{truth_, nullptr, nullptr, nullptr}, std::nullopt};
  }
  Perception seen = perceiver_->perceive();
  to_truth_.clear();
  if (seen.sighting) {
    const std::lock_guard lock(truth_mutex_);
    for (const ItemMatch& m : matchItems(truth_, seen.sighting->table)) to_truth_[m.detected_id] = m.true_id;
  }
  return seen;
}

std::optional<Action> SimulatedCell::ground(const Action& decided) const {
  return withItemIds(decided, [&](const std::string& id) -> std::optional<std::string> {
    const auto it = to_truth_.find(id);
    if (it == to_truth_.end()) return std::nullopt;
    return it->second;
  });
}

ActionEffects SimulatedCell::applyToWorld(const Action* grounded, const Action& decided) {
  ActionEffects effects;
  const std::lock_guard lock(truth_mutex_);
  if (grounded) {
    StepOutcome outcome = simulator_.apply(truth_, *grounded, outcome_rng_);
    truth_ = std::move(outcome.state);
    effects.trips = outcome.trips;
    effects.binned = std::move(outcome.binned);
    effects.dropped = std::move(outcome.dropped);
    effects.events = std::move(outcome.events);
  } else {
    effects.events.push_back("nothing there: " + describe(decided));
  }
  if (options_.record_world) effects.world_after = truth_;
  return effects;
}

CellActionResult SimulatedCell::execute(const Action& decided, const TableState& observed, ExecutionControl& control,
                                        const StepCallback& on_step, const HoldCallback& on_hold) {
  CellActionResult result;
  std::optional<Action> renamed;
  if (perceiver_) renamed = ground(decided);
  const Action* grounded = perceiver_ ? (renamed ? &*renamed : nullptr) : &decided;
  if (!grounded) ++phantoms_;
  if (executor_) {
    gripper_->setSomethingToGrasp(grounded != nullptr);
    const double start = clock_->now();
    result.execution = executor_->execute(decided, observed, &control, on_step, on_hold);
    result.seconds = options_.overheads.actionSeconds(clock_->now() - start, result.execution.bin_trips);
  } else {
    const Result<double> seconds = options_.time_model->seconds(decided, observed);
    if (seconds) {
      result.seconds = *seconds;
    } else {
      result.execution.status = ExecutionStatus::Failed;
      result.execution.message = seconds.reason;
    }
  }
  if (result.execution.succeeded()) {
    result.effects = applyToWorld(grounded, decided);
  } else {
    // Stopped part-way: the world is left as it was (what the fingers hold stays held above it).
    result.effects.events.push_back(result.execution.message);
    if (options_.record_world) result.effects.world_after = truth();
  }
  if (perceiver_) {
    perceiver_->acted(decided, observed);
    if (options_.show) options_.show(truth());
  }
  return result;
}

}  // namespace busboy
