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

#include "devices/devices.h"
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
  std::uint64_t seed = 1;              // busboy-eval's --seed: outcomes, camera noise, the policy's choices
  RunMode mode = RunMode::Step;
  double speed_fraction = 1.0;         // of the arm's planned speed, (0, 1]
  TableState scene{TableSize{}};       // the table to clear
  // Where the scene came from: the tier it was generated for (its episode seed is then the one
  // busboy-eval gives scene 0 of that tier), else a scene file or an edited table.
  std::optional<Tier> tier;
  std::string table_label;             // "Tier 2, seed 3", "kitchen.json", ...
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
};

}  // namespace busboy
