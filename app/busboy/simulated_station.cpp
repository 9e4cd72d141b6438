#include "simulated_station.h"

#include <stdexcept>

#include "common/rng.h"
#include "perception/item_detector.h"
#include "planning/policy.h"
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
  SimulatedSession(const RunRequest& request, const PlanningModel& model, std::shared_ptr<const CellMotion> motion,
                   std::shared_ptr<const TimeModel> time, CameraRig& rig, const NoiseModel& noise, double pace,
                   Arm* arm, Gripper* gripper)
      : time_(std::move(time)),
        cost_(*time_, model, noise, request.drop_penalty_s),
        simulator_(model, noise),
        policy_(makePolicy(request.policy, model, &cost_)),
        seed_(SimulatedStation::episodeSeed(request)),
        parameters_({{"bin_delay_s", request.bin_delay_s}, {"drop_penalty_s", request.drop_penalty_s},
                     {"table", request.table_label}, {"episode_seed", seed_}, {"pace", pace}}) {
    KinematicTimeModel::Parameters overheads;
    overheads.bin_delay_s = request.bin_delay_s;
    cell_ = perceivingTwinCell(rig, std::move(motion), overheads, request.scene, seed_, simulator_,
                               TwinCellOptions{pace, true, arm, gripper});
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
                                            std::shared_ptr<const CellMotion> motion, std::shared_ptr<const TimeModel> time,
                                            CameraRig& rig, const NoiseModel& noise, double pace, Arm* arm,
                                            Gripper* gripper) {
  if (request.scene.empty()) throw std::invalid_argument("the table is empty: there is nothing to clear");
  return std::make_unique<SimulatedSession>(request, model, std::move(motion), std::move(time), rig, noise, pace, arm,
                                            gripper);
}

SimulatedStation::SimulatedStation(SimulatedStationOptions options)
    : options_(std::move(options)), model_(defaultPlanningModel()), noise_(options_.noise ? NoiseModel{} : NoiseModel::off()) {
  if (options_.pace < 0.0) throw std::invalid_argument("the simulated cell's pace must not be negative");
  UrdfRobot robot = loadCellRobot(options_.arm, options_.urdf, options_.mesh_paths);
  motion_ = std::make_shared<CellMotion>(std::move(robot.model), model_.cell);
  CameraRigOptions rig;
  rig.arm = options_.arm;
  rig.urdf = options_.urdf;
  rig.mesh_paths = options_.mesh_paths;
  rig.noise = options_.noise;
  rig_ = std::make_unique<CameraRig>(rig, model_.cell);
  models_ = std::make_unique<KinematicTimeModels>(motion_);
}

SimulatedStation::~SimulatedStation() = default;

std::string SimulatedStation::name() const {
  return "simulated cell (twin: " + motion_->robot().parameters().name + ", Robotiq 2F-85, D455" +
         (options_.noise ? "" : ", noise off") + ")";
}

std::uint64_t SimulatedStation::episodeSeed(const RunRequest& request) {
  return request.tier ? tierSceneSeed(*request.tier, request.seed, 0) : repeatedSceneSeed(request.seed, 0);
}

std::unique_ptr<RunSession> SimulatedStation::open(const RunRequest& request) {
  return openTwinSession(request, model_, motion_, timeModel(request.bin_delay_s), *rig_, noise_, options_.pace);
}

std::optional<Sighting> SimulatedStation::look(const TableState& scene) {
  return lookThroughRig(*rig_, model_.cell, scene, ++looks_);
}

std::shared_ptr<const TimeModel> SimulatedStation::timeModel(double bin_delay_s) const { return models_->get(bin_delay_s); }

Sighting lookThroughRig(CameraRig& rig, const CellParameters& cell, const TableState& scene, std::uint64_t index) {
  Rng rng(mixSeed(index, "console look"));
  auto frame = std::make_shared<RgbdFrame>(rig.shoot(scene, rng));
  frame->captured_at = std::chrono::steady_clock::now();
  auto detection = std::make_shared<Detection>(detectItems(*frame, cell));
  nameByKind(*detection);
  Sighting s;
  s.table = detection->state;
  s.frame = std::move(frame);
  s.detection = std::move(detection);
  return s;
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
