// The backend a console runs on, behind one interface: the simulated cell (the twin plays arm,
// gripper and camera) or, later, the real one. The console's engine asks it for one session per
// run and never knows which it has; the app wires the backend (design.md: only app sees
// everything).
//
// Threading: a station and its sessions are made and used on the console's engine thread (the
// twin's camera owns a GL context there), but for the reads marked safe from any thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "calibration/charuco_board.h"
#include "common/result.h"
#include "devices/devices.h"
#include "model/camera_frame.h"
#include "model/cell_file.h"
#include "model/joints.h"
#include "planning/planning_model.h"
#include "run/cell.h"
#include "run/clearing_run.h"
#include "scenario/tiers.h"
#include "sim/time_model.h"

namespace busboy {

// What the operator chose for a run.
struct RunRequest {
  std::string policy = "consolidate";  // random, pull, stack, consolidate
  double bin_delay_s = 0.0;            // each way to the bin, s
  double drop_penalty_s = 60.0;        // consolidate's price of a dropped item, s
  std::uint64_t seed = 1;  // busboy-eval's --seed: outcomes, camera noise, the policy's choices
  RunMode mode = RunMode::Step;
  double speed_fraction = 1.0;    // of the arm's planned speed, (0, 1]
  TableState scene{TableSize{}};  // the table to clear
  // Where the scene came from: the tier it was generated for (its episode seed is then the one
  // busboy-eval gives scene 0 of that tier), else a scene file or an edited table.
  std::optional<Tier> tier;
  std::string table_label;  // "Tier 2, seed 3", "kitchen.json", ...
};

// Everything one run needs, owned together for the run's length.
class RunSession {
 public:
  RunSession() = default;
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;
  RunSession(RunSession&&) = delete;
  RunSession& operator=(RunSession&&) = delete;
  virtual ~RunSession() = default;

  virtual Cell& cell() = 0;
  virtual const Policy& policy() const = 0;
  virtual RunSettings settings() const = 0;
  // The policy's parameters as the run log stores them.
  virtual nlohmann::json parameters() const = 0;
  // The simulated world's true table (safe from any thread); nullopt for a real cell.
  virtual std::optional<TableState> truth() const = 0;
};

class Station {
 public:
  Station() = default;
  Station(const Station&) = delete;
  Station& operator=(const Station&) = delete;
  Station(Station&&) = delete;
  Station& operator=(Station&&) = delete;
  virtual ~Station() = default;

  virtual std::string name() const = 0;  // "simulated cell (twin)"
  virtual bool simulated() const = 0;
  virtual const PlanningModel& model() const = 0;
  // The session of one run; throws std::invalid_argument naming a bad choice (an unknown policy).
  virtual std::unique_ptr<RunSession> open(const RunRequest& request) = 0;
  // A look at `scene` before any run (the simulated camera's frame of it, detected), leaving the
  // sessions' cameras and their noise untouched; nullopt where the station cannot look.
  virtual std::optional<Sighting> look(const TableState& scene) = 0;
  // The time model that the run's policy is priced with, for "Before choosing". Thread-safe.
  virtual std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const = 0;

  // The calibration dock's needs (console/cell_calibration.h), each on the engine thread. A
  // station that cannot do one refuses it with the reason.
  // The cell this station stands for: its cell file (--cell), else the design's cell. The dock
  // compares a calibration with it and saves the calibration into a copy of it.
  virtual CellFile cellFile() const { return defaultCellFile(); }
  // The board the cell is calibrated with, board_to_table where its printed face lies.
  virtual CharucoBoardSpec calibrationBoard() const { return CharucoBoardSpec{}; }
  // One frame of the table with calibrationBoard() lying on it (step 1): the simulated cell lays
  // it on the twin's table for the frame; a real camera sees the board the operator laid.
  virtual Result<RgbdFrame> boardFrame() {
    return Result<RgbdFrame>::refused("this station cannot take a frame of the board");
  }
  // The tool centre point's position in the robot's base frame (m) while it rests on
  // `point_in_table` (step 2): the simulated arm moves there; a real arm is where the operator
  // jogged it, and `point_in_table` only says where that should be.
  virtual Result<Eigen::Vector3d> touchPoint(const Eigen::Vector3d& point_in_table) {
    (void)point_in_table;
    return Result<Eigen::Vector3d>::refused("this station cannot read its tool centre point");
  }
};

}  // namespace busboy
