// The simulated cells busboy-eval runs on the twin: the simulated arm and gripper execute every
// action, and every decision is made from what the twin's D455 sees (perception and tracking,
// run/table_perceiver.h), never from the simulator's truth.
#pragma once

#include <filesystem>

#include <memory>

#include "camera_rig.h"
#include "sim/evaluation.h"
#include "sim/simulated_cell.h"

namespace busboy {

struct TwinCellOptions {
  double real_time_factor = 0.0;  // 0: as fast as possible; 1: the arm moves in real time
  bool record_world = false;      // keep the true state after every action
  // A controller's arm and gripper (or its emulator's) to carry out the actions instead of the
  // simulated ones; the twin's table follows what they did. Both or neither; they must outlive
  // the cell.
  Arm* arm = nullptr;
  Gripper* gripper = nullptr;
  // A camera to see the table through instead of the rig's (a recording played back); the
  // twin's world then only takes the actions' outcomes.
  std::shared_ptr<Camera> camera;
  // Also write every frame the cell perceives into a new recording in this folder.
  std::filesystem::path record_to;
};

// One simulated cell on `scene` whose decisions come from what `rig`'s camera sees, its noise
// seeded from mixSeed(seed, "observer"). The rig and the simulator must outlive the cell.
std::unique_ptr<SimulatedCell> perceivingTwinCell(CameraRig& rig,
                                                  std::shared_ptr<const CellMotion> motion,
                                                  const KinematicTimeModel::Parameters& overheads,
                                                  const TableState& scene, std::uint64_t seed,
                                                  const OutcomeSimulator& simulator,
                                                  const TwinCellOptions& options = {});

// One cell per episode; each worker thread makes its camera rig (a GL context) on its first
// episode and keeps it. The camera's noise of an episode is seeded from mixSeed(seed, "observer").
CellFactory perceivingTwinCells(std::shared_ptr<const CellMotion> motion,
                                const KinematicTimeModel::Parameters& overheads,
                                const CameraRigOptions& rig = {},
                                const CellParameters& cell = defaultCell());

}  // namespace busboy
