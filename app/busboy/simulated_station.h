// The simulated cell as the console's station: the twin's arm and gripper execute every action
// (paced to real time, or faster), and every decision is made from what the twin's D455 sees,
// exactly as busboy-eval --devices twin --perception on runs an episode, so a run here and an
// evaluation there of the same table, policy and seed agree.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "camera_rig.h"
#include "cli/cell_option.h"
#include "execution/cell_motion.h"
#include "sim/kinematic_time_model.h"
#include "sim/noise_model.h"
#include "station.h"

namespace busboy {

struct SimulatedStationOptions {
  std::string arm = "ur5";
  std::filesystem::path urdf;                     // empty: the project's cell for `arm`
  std::vector<std::filesystem::path> mesh_paths;  // searched before the project's resources
  // Wall-clock seconds per simulated second of arm motion: 1 real time, 0 as fast as possible.
  double pace = 1.0;
  bool noise = true;  // the outcome noise (slips, drops) and the camera's
  // Each run's frames recorded into a new folder here (run-<UTC time>); empty: not recorded.
  std::filesystem::path record_dir;
  // The table seen through this recording, played back, instead of the twin's camera.
  std::filesystem::path playback;
  // The cell (--cell): its sizes, and with a file the arm's base and tool offset; `arm` names the
  // arm.
  cli::ToolCell cell;
};

// The planning model of `cell`, kept for the life of the process (sessions may hold a reference
// past the station that opened them, as they may to defaultPlanningModel(), which it is without a
// cell file). Thread-safe.
const PlanningModel& stationModel(const cli::ToolCell& cell);

// The folder a run started now is recorded into: `dir`/run-YYYYMMDD-HHMMSS (a suffix when taken).
std::filesystem::path newRecordingFolder(const std::filesystem::path& dir);

// The kinematic time models of a cell's motion, one per bin delay, made once each. Thread-safe.
class KinematicTimeModels {
 public:
  explicit KinematicTimeModels(std::shared_ptr<const CellMotion> motion)
      : motion_(std::move(motion)) {}
  std::shared_ptr<const TimeModel> get(double bin_delay_s) const;

 private:
  std::shared_ptr<const CellMotion> motion_;
  mutable std::mutex mutex_;
  mutable std::map<double, std::shared_ptr<const TimeModel>> models_;
};

// A frame detected in the cell, items named by kind.
Sighting sightingOf(std::shared_ptr<RgbdFrame> frame, const CellParameters& cell);
// The twin camera's look at `scene` (the `index`th look: its noise seed), detected in the cell.
Sighting lookThroughRig(CameraRig& rig, const CellParameters& cell, const TableState& scene,
                        std::uint64_t index);

// What a twin session's cell uses besides the twin: a controller's arm and gripper (both or
// neither), a camera instead of the twin's (a recording played back), and where to record what
// the cell perceives (empty: nowhere).
struct SessionDevices {
  Arm* arm = nullptr;
  Gripper* gripper = nullptr;
  std::shared_ptr<Camera> camera;
  std::filesystem::path record_to;
};

// One run's session on the twin's table (its camera, the outcome simulator, the policy), with the
// actions carried out by the devices' arm and gripper when given, else by the twin's own
// simulated devices paced by `pace`. Throws std::invalid_argument for an empty table.
std::unique_ptr<RunSession> openTwinSession(const RunRequest& request, const PlanningModel& model,
                                            std::shared_ptr<const CellMotion> motion,
                                            std::shared_ptr<const TimeModel> time, CameraRig& rig,
                                            const NoiseModel& noise, double pace,
                                            const SessionDevices& devices = {});

class SimulatedStation final : public Station {
 public:
  // Loads the URDF and meshes and makes the camera rig's GL context on the calling thread;
  // throws what those throw.
  explicit SimulatedStation(SimulatedStationOptions options);
  SimulatedStation(const SimulatedStation&) = delete;
  SimulatedStation& operator=(const SimulatedStation&) = delete;
  SimulatedStation(SimulatedStation&&) = delete;
  SimulatedStation& operator=(SimulatedStation&&) = delete;
  ~SimulatedStation() override;

  std::string name() const override;
  bool simulated() const override { return true; }
  const PlanningModel& model() const override { return model_; }
  std::unique_ptr<RunSession> open(const RunRequest& request) override;
  std::optional<Sighting> look(const TableState& scene) override;
  std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const override;
  // The calibration dock's: the board lies centred on the twin's table, its face kBoardLift up.
  CellFile cellFile() const override { return options_.cell.file; }
  CharucoBoardSpec calibrationBoard() const override;
  // Lays the board on the twin's table, takes one frame through the twin's D455 (its pose, its
  // intrinsics, its noise) and takes the board away. Refused when playing a recording.
  Result<RgbdFrame> boardFrame() override;
  // Moves the simulated arm top-down onto the point (closed-form IK with the cell's true base)
  // and reads its TCP back from the joints by forward kinematics, in the base frame.
  Result<Eigen::Vector3d> touchPoint(const Eigen::Vector3d& point_in_table) override;
  const SimulatedStationOptions& options() const { return options_; }

  // The seed busboy-eval gives the episode of this request's table (scene 0 of its tier, or
  // run 0 of a scene file).
  static std::uint64_t episodeSeed(const RunRequest& request);

 private:
  SimulatedStationOptions options_;
  const PlanningModel& model_;
  std::shared_ptr<const CellMotion> motion_;
  std::unique_ptr<CameraRig> rig_;
  NoiseModel noise_;
  std::unique_ptr<KinematicTimeModels> models_;
  std::uint64_t looks_ = 0;
  // The twin's D455 for the board's frames, made at the first: the rig keeps its scene to itself.
  std::optional<JointVector>
      touched_at_;  // the arm's joints at the last point touched (IK's nearest solution)
};

}  // namespace busboy
