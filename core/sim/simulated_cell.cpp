#include "sim/simulated_cell.h"

#include <chrono>
#include <stdexcept>

#include "perception/detection_score.h"

namespace busboy {

SimulatedCell::SimulatedCell(const TableState& scene, const OutcomeSimulator& simulator,
                             std::uint64_t seed, SimulatedCellOptions options)
    : simulator_(simulator),
      options_(std::move(options)),
      outcome_rng_(mixSeed(seed, "outcome")),
      truth_(scene) {
  if (!options_.motion && !options_.time_model) {
    throw std::invalid_argument("a simulated cell needs a motion model (devices) or a time model");
  }
  if ((options_.devices_arm == nullptr) != (options_.devices_gripper == nullptr)) {
    throw std::invalid_argument(
        "a simulated cell takes other devices as an arm and a gripper together");
  }
  if (options_.devices_arm && !options_.motion) {
    throw std::invalid_argument(
        "a simulated cell with other devices needs the motion model they execute");
  }
  if (options_.devices_arm) {
    executor_ = std::make_unique<ActionExecutor>(*options_.motion, *options_.devices_arm,
                                                 *options_.devices_gripper);
  } else if (options_.motion) {
    const CellMotion& m = *options_.motion;
    clock_ = std::make_shared<SimulatedClock>(options_.real_time_factor);
    arm_ = std::make_unique<SimulatedArm>(m.robot(), m.home(), clock_, m.limits(),
                                          m.checkpointSpacing());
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
  if (options_.devices_arm) return "the controller's devices, with a simulated table";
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
    for (const ItemMatch& m : matchItems(truth_, seen.sighting->table))
      to_truth_[m.detected_id] = m.true_id;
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

CellActionResult SimulatedCell::execute(const Action& decided, const TableState& observed,
                                        ExecutionControl& control, const StepCallback& on_step,
                                        const HoldCallback& on_hold) {
  CellActionResult result;
  std::optional<Action> renamed;
  if (perceiver_) renamed = ground(decided);
  const Action* grounded = perceiver_ ? (renamed ? &*renamed : nullptr) : &decided;
  if (!grounded) ++phantoms_;
  if (executor_) {
    if (gripper_) gripper_->setSomethingToGrasp(grounded != nullptr);
    const auto wall = std::chrono::steady_clock::now();
    const double start = clock_ ? clock_->now() : 0.0;
    result.execution = executor_->execute(decided, observed, &control, on_step, on_hold);
    const double took =
        clock_ ? clock_->now() - start
               : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    result.seconds = options_.overheads.actionSeconds(took, result.execution.bin_trips);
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
