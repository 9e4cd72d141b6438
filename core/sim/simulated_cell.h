// The simulated cell: a world whose true table state the outcome simulator moves on, seen either
// as it truly is or through a camera (the twin's simulated D455, through the same perception the
// real cell uses), with each action either carried out by the simulated arm and gripper through
// the executor (timed by their clock) or timed by a time model alone (batch evaluation at speed).
//
// A decision names perceived items; the world needs the true items they are. Each perceived item
// is the true item it was matched to in the frame (nearest of its kind, within a gate: a stand-in
// for the gripper meeting whatever is at that place). A decision naming a phantom (no true item)
// meets nothing: the gripper closes empty.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "common/rng.h"
#include "execution/action_executor.h"
#include "run/cell.h"
#include "run/table_perceiver.h"
#include "sim/kinematic_time_model.h"
#include "sim/outcome_simulator.h"
#include "sim/simulated_devices.h"
#include "sim/time_model.h"

namespace busboy {

struct SimulatedCellOptions {
  // With a motion model: the simulated arm and gripper execute every action, which takes what
  // their clock says plus these overheads (sensing, planning, bin delays).
  std::shared_ptr<const CellMotion> motion;
  KinematicTimeModel::Parameters overheads{};
  double real_time_factor = 0.0;  // 0: as fast as possible; 1: paced to real time
  // With a motion model and these two: a real controller's arm and gripper (or its emulator's)
  // execute every action instead of the simulated ones, timed by the wall clock, and the world
  // follows what they carried out. They must outlive the cell.
  Arm* devices_arm = nullptr;
  Gripper* devices_gripper = nullptr;
  // Without one: the time model times every action (which must outlive the cell).
  const TimeModel* time_model = nullptr;
  // With a camera, the table is perceived through it; `show` is called with the true state
  // whenever it changes, so the camera's scene shows it.
  std::shared_ptr<Camera> camera;
  std::function<void(const TableState&)> show;
  PerceiverSettings perception{};
  // Keep the true state after every action in its effects (tests and the console; batch
  // evaluation does without the copies).
  bool record_world = true;
};

class SimulatedCell final : public Cell {
 public:
  // seed: the world's outcomes draw from mixSeed(seed, "outcome"). The simulator must outlive
  // the cell. Throws std::invalid_argument with neither a motion model nor a time model.
  SimulatedCell(const TableState& scene, const OutcomeSimulator& simulator, std::uint64_t seed,
                SimulatedCellOptions options);

  std::string_view name() const override;
  Arm* arm() override { return options_.devices_arm ? options_.devices_arm : arm_.get(); }
  Gripper* gripper() override {
    return options_.devices_gripper ? options_.devices_gripper : gripper_.get();
  }
  Camera* camera() override { return options_.camera.get(); }
  Perception perceive() override;
  CellActionResult execute(const Action& decided, const TableState& observed,
                           ExecutionControl& control, const StepCallback& on_step,
                           const HoldCallback& on_hold) override;
  int itemsOnTable() const override;

  // The true table state (a copy: safe from any thread).
  TableState truth() const;
  // Puts another table in front of the cell (between runs: the simulated "reset table").
  void setTruth(const TableState& truth);
  // Null when other devices execute the actions.
  SimulatedArm* simulatedArm() { return arm_.get(); }
  SimulatedGripper* simulatedGripper() { return gripper_.get(); }
  const TablePerceiver* perceiver() const { return perceiver_.get(); }
  int phantoms() const { return phantoms_; }  // decisions that named an item not there

 private:
  // The decided action in the true items' names; nullopt for a phantom. Only for a perceiving
  // cell (one that sees the truth names the true items already).
  std::optional<Action> ground(const Action& decided) const;
  // `grounded`: the true action, or null for a phantom.
  ActionEffects applyToWorld(const Action* grounded, const Action& decided);

  const OutcomeSimulator& simulator_;
  SimulatedCellOptions options_;
  Rng outcome_rng_;
  mutable std::mutex truth_mutex_;
  TableState truth_;
  std::shared_ptr<SimulatedClock> clock_;
  std::unique_ptr<SimulatedArm> arm_;
  std::unique_ptr<SimulatedGripper> gripper_;
  std::unique_ptr<ActionExecutor> executor_;
  std::unique_ptr<TablePerceiver> perceiver_;
  std::map<std::string, std::string> to_truth_;  // perceived id -> true id, from the last frame
  int phantoms_ = 0;
};

}  // namespace busboy
