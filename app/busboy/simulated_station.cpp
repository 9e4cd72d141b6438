#include "simulated_station.h"

#include <ctime>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "charuco_texture.h"
#include "common/format.h"
#include "common/log.h"
#include "common/rng.h"
#include "kinematics/inverse_kinematics.h"
#include "perception/item_detector.h"
#include "planning/policy.h"
#include "recording/recorded_camera.h"
#include "scenario/tiers.h"
#include "sim/evaluation.h"
#include "sim/outcome_simulator.h"
#include "sim/simulated_cell.h"
#include "sim/time_model_cost.h"
#include "twin_cells.h"

namespace busboy {
namespace {

class SimulatedSession final : public RunSession {
 public:
  SimulatedSession(const RunRequest& request, const PlanningModel& model,
                   std::shared_ptr<const CellMotion> motion, std::shared_ptr<const TimeModel> time,
                   CameraRig& rig, const NoiseModel& noise, double pace,
                   const SessionDevices& devices)
      : time_(std::move(time)),
        cost_(*time_, model, noise, request.drop_penalty_s),
        simulator_(model, noise),
        policy_(makePolicy(request.policy, model, &cost_)),
        seed_(SimulatedStation::episodeSeed(request)),
        parameters_({{"bin_delay_s", request.bin_delay_s},
                     {"drop_penalty_s", request.drop_penalty_s},
                     {"table", request.table_label},
                     {"episode_seed", seed_},
                     {"pace", pace}}) {
    KinematicTimeModel::Parameters overheads;
    overheads.bin_delay_s = request.bin_delay_s;
    cell_ = perceivingTwinCell(rig, std::move(motion), overheads, request.scene, seed_, simulator_,
                               TwinCellOptions{pace, true, devices.arm, devices.gripper,
                                               devices.camera, devices.record_to});
    settings_.mode = request.mode;
    settings_.seed = seed_;
    settings_.rules = &model;
    settings_.predictor = &cost_;
    settings_.record_actions = true;
    settings_.publish = true;
    settings_.faults = FaultHandling::WaitForOperator;
  }

  Cell& cell() override { return *cell_; }
  const Policy& policy() const override { return *policy_; }
  RunSettings settings() const override { return settings_; }
  nlohmann::json parameters() const override { return parameters_; }
  std::optional<TableState> truth() const override { return cell_->truth(); }

 private:
  std::shared_ptr<const TimeModel> time_;
  TimeModelCost cost_;
  OutcomeSimulator simulator_;
  std::unique_ptr<Policy> policy_;
  std::uint64_t seed_;
  nlohmann::json parameters_;
  std::unique_ptr<SimulatedCell> cell_;
  RunSettings settings_;
};

}  // namespace

std::unique_ptr<RunSession> openTwinSession(const RunRequest& request, const PlanningModel& model,
                                            std::shared_ptr<const CellMotion> motion,
                                            std::shared_ptr<const TimeModel> time, CameraRig& rig,
                                            const NoiseModel& noise, double pace,
                                            const SessionDevices& devices) {
  if (request.scene.empty())
    throw std::invalid_argument("the table is empty: there is nothing to clear");
  return std::make_unique<SimulatedSession>(request, model, std::move(motion), std::move(time), rig,
                                            noise, pace, devices);
}

std::filesystem::path newRecordingFolder(const std::filesystem::path& dir) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "run-%Y%m%d-%H%M%S", &utc);
  std::filesystem::path folder = dir / stamp;
  for (int n = 2; std::filesystem::exists(folder); ++n)
    folder = dir / (std::string(stamp) + "-" + std::to_string(n));
  return folder;
}

const PlanningModel& stationModel(const cli::ToolCell& cell) {
  if (!cell.path) return defaultPlanningModel();
  static std::mutex mutex;
  static std::deque<std::pair<std::string, PlanningModel>> models;  // references stay valid
  const std::string key = cellFileToJson(cell.file).dump();
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& [k, model] : models) {
    if (k == key) return model;
  }
  return models.emplace_back(key, makePlanningModel(cell.file.cell)).second;
}

SimulatedStation::SimulatedStation(SimulatedStationOptions options)
    : options_(std::move(options)),
      model_(stationModel(options_.cell)),
      noise_(options_.noise ? NoiseModel{} : NoiseModel::off()) {
  if (options_.pace < 0.0)
    throw std::invalid_argument("the simulated cell's pace must not be negative");
  UrdfRobot robot = loadCellRobot(options_.arm, options_.urdf, options_.mesh_paths);
  cli::placeRobot(robot, options_.cell);
  motion_ = std::make_shared<CellMotion>(std::move(robot.model), model_.cell);
  CameraRigOptions rig;
  rig.arm = options_.arm;
  rig.urdf = options_.urdf;
  rig.mesh_paths = options_.mesh_paths;
  rig.noise = options_.noise;
  // The twin's camera where the cell file puts it (the design's overhead D455 without one).
  rig.intrinsics = options_.cell.file.intrinsics;
  rig.camera_to_table = options_.cell.file.camera_to_table;
  rig_ = std::make_unique<CameraRig>(rig, model_.cell);
  models_ = std::make_unique<KinematicTimeModels>(motion_);
  if (!options_.playback.empty())
    (void)RecordedCamera(options_.playback);  // refused now, not mid-run
}

SimulatedStation::~SimulatedStation() = default;

std::string SimulatedStation::name() const {
  return "simulated cell (twin: " + motion_->robot().parameters().name + ", Robotiq 2F-85, " +
         (options_.playback.empty() ? std::string("D455")
                                    : "the recording " + options_.playback.string()) +
         (options_.noise ? "" : ", noise off") + ")";
}

std::uint64_t SimulatedStation::episodeSeed(const RunRequest& request) {
  return request.tier ? tierSceneSeed(*request.tier, request.seed, 0)
                      : repeatedSceneSeed(request.seed, 0);
}

std::unique_ptr<RunSession> SimulatedStation::open(const RunRequest& request) {
  SessionDevices devices;
  // A recording plays from its first frame for every run.
  if (!options_.playback.empty())
    devices.camera = std::make_shared<RecordedCamera>(options_.playback);
  if (!options_.record_dir.empty()) {
    devices.record_to = newRecordingFolder(options_.record_dir);
    log(LogLevel::Info, "recording this run's frames into " + devices.record_to.string());
  }
  return openTwinSession(request, model_, motion_, timeModel(request.bin_delay_s), *rig_, noise_,
                         options_.pace, devices);
}

std::optional<Sighting> SimulatedStation::look(const TableState& scene) {
  if (options_.playback.empty()) return lookThroughRig(*rig_, model_.cell, scene, ++looks_);
  // What the recording shows first: the table a run from it starts on.
  auto frame = std::make_shared<RgbdFrame>();
  if (!RecordedCamera(options_.playback).capture(*frame, std::chrono::milliseconds(1000)))
    return std::nullopt;
  return sightingOf(std::move(frame), model_.cell);
}

std::shared_ptr<const TimeModel> SimulatedStation::timeModel(double bin_delay_s) const {
  return models_->get(bin_delay_s);
}

CharucoBoardSpec SimulatedStation::calibrationBoard() const {
  CharucoBoardSpec board;
  board.board_to_table.translation().z() += kBoardLift;  // where the twin draws its face
  return board;
}

Result<RgbdFrame> SimulatedStation::boardFrame() {
  if (!options_.playback.empty()) {
    return Result<RgbdFrame>::refused("the station plays the recording " +
                                      options_.playback.string() +
                                      ": no board can be laid on its table");
  }
  // The board on the bare table, through the twin's own camera. The board as drawn lies on the
  // spec's pose; makeCharucoBoardNode lifts it by kBoardLift.
  Rng rng(mixSeed(++looks_, "console board frame"));
  RgbdFrame frame = rig_->shootWithDecal(TableState(model_.cell.table),
                                         makeCharucoBoardNode(CharucoBoardSpec{}), rng);
  frame.captured_at = std::chrono::steady_clock::now();
  log(LogLevel::Info, "calibration: took a frame of the board on the twin's table");
  return Result<RgbdFrame>::success(std::move(frame));
}

Result<Eigen::Vector3d> SimulatedStation::touchPoint(const Eigen::Vector3d& point_in_table) {
  const RobotModel& robot = motion_->robot();
  const std::string where = "(" + formatFixed(point_in_table.x(), 3) + ", " +
                            formatFixed(point_in_table.y(), 3) + ", " +
                            formatFixed(point_in_table.z(), 3) + ") m";
  const IkResult ik = inverseKinematics(robot, topDownToolPose(point_in_table, 0.0));
  const JointVector from = touched_at_.value_or(motion_->home());
  const std::optional<JointVector> q =
      ik.reachable() ? nearestSolution(robot, ik, from) : std::nullopt;
  if (!q) {
    return Result<Eigen::Vector3d>::refused("the arm cannot reach " + where + " tool down" +
                                            (ik.reason.empty() ? std::string() : ": " + ik.reason));
  }
  touched_at_ = *q;
  // The TCP as the controller reports it: forward kinematics of the joints, in the base frame.
  const Eigen::Vector3d tcp = robot.baseInTable().inverse() * toolPose(robot, *q).translation();
  log(LogLevel::Info, "calibration: the arm touched " + where);
  return Result<Eigen::Vector3d>::success(tcp);
}

Sighting sightingOf(std::shared_ptr<RgbdFrame> frame, const CellParameters& cell) {
  auto detection = std::make_shared<Detection>(detectItems(*frame, cell));
  nameByKind(*detection);
  Sighting s;
  s.table = detection->state;
  s.frame = std::move(frame);
  s.detection = std::move(detection);
  return s;
}

Sighting lookThroughRig(CameraRig& rig, const CellParameters& cell, const TableState& scene,
                        std::uint64_t index) {
  Rng rng(mixSeed(index, "console look"));
  auto frame = std::make_shared<RgbdFrame>(rig.shoot(scene, rng));
  frame->captured_at = std::chrono::steady_clock::now();
  return sightingOf(std::move(frame), cell);
}

std::shared_ptr<const TimeModel> KinematicTimeModels::get(double bin_delay_s) const {
  std::lock_guard lock(mutex_);
  std::shared_ptr<const TimeModel>& m = models_[bin_delay_s];
  if (!m) {
    KinematicTimeModel::Parameters p;
    p.bin_delay_s = bin_delay_s;
    m = std::make_shared<KinematicTimeModel>(motion_, p);
  }
  return m;
}

}  // namespace busboy
