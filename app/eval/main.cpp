// busboy-eval: the batch evaluator. Runs policies over the paper's tiers (or one scene file) on
// the simulated cell and prints Table I, once per bin delay.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "common/format.h"
#include "common/log.h"
#include "eval/eval_options.h"
#include "kinematics/urdf_robot.h"
#include "model/scene_file.h"
#include "sim/calibration.h"
#include "sim/evaluation.h"
#include "sim/kinematic_time_model.h"
#include "sim/report.h"
#include "sim/time_model_cost.h"
#include "twin_cells.h"

namespace {

using namespace busboy;

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": write error");
}

std::shared_ptr<const CellMotion> loadCellMotion(const EvalOptions& o, const PlanningModel& model) {
  UrdfRobot robot = loadCellRobot(o.arm, o.urdf_file ? std::filesystem::path(*o.urdf_file) : std::filesystem::path(),
                                  {o.mesh_paths.begin(), o.mesh_paths.end()});
  return std::make_shared<CellMotion>(std::move(robot.model), model.cell);
}

std::unique_ptr<TimeModel> makeTimeModel(const EvalOptions& o, const std::shared_ptr<const CellMotion>& motion,
                                         double bin_delay, double sensing_s) {
  if (o.time_model == "simple") return std::make_unique<SimpleTimeModel>();
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = bin_delay;
  p.sensing_s = sensing_s;
  return std::make_unique<KinematicTimeModel>(motion, p);
}

int calibrate(const EvalOptions& o, const std::vector<SceneSet>& sets, const PlanningModel& model,
              const std::shared_ptr<const CellMotion>& motion, EvaluationSettings settings) {
  settings.policies = {"random"};
  KinematicTimeModel::Parameters p;
  p.sensing_s = 0.0;
  const KinematicTimeModel zero(motion, p);
  const Calibration c = calibrateActionOverhead(evaluate(sets, settings, model, zero));
  std::cout << "busboy-eval: calibration of the per-action overhead on Random, " << o.scenes
            << " scenes per tier, seed " << o.seed << ", noise " << (o.noise ? "on" : "off") << "\n\n"
            << "planning_s = " << formatFixed(p.planning_s, 2) << " s (fixed), fitted sensing_s = "
            << formatFixed(c.overhead_s, 3) << " s; largest error "
            << formatFixed(100.0 * c.worst_error, 1) << "%\n\n| Tier | Predicted (s) | Paper (s) | Error |\n|---|---:|---:|---:|\n";
  for (const CalibratedTier& t : c.tiers) {
    std::cout << "| " << t.tier << " | " << formatFixed(t.predicted_s, 1) << " | " << formatFixed(t.paper_s, 1)
              << " | " << formatFixed(100.0 * t.relative_error, 1) << "% |\n";
  }
  return 0;
}

int run(const EvalOptions& o) {
  const PlanningModel& model = defaultPlanningModel();
  std::vector<SceneSet> sets;
  if (o.scene_file) {
    SceneDocument doc = loadScene(*o.scene_file, model.cell);
    for (const std::string& w : doc.warnings) log(LogLevel::Warning, *o.scene_file + ": " + w);
    sets.push_back(repeatedScene(std::filesystem::path(*o.scene_file).stem().string(), doc.state,
                                 o.scenes, o.seed));
  } else {
    for (const Tier t : o.tiers) sets.push_back(generateTierScenes(t, o.scenes, o.seed, model.cell));
  }
  EvaluationSettings settings;
  settings.policies = o.policies;
  settings.noise = o.noise ? NoiseModel{} : NoiseModel::off();
  settings.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::shared_ptr<const CellMotion> motion =
      o.time_model == "kinematic" ? loadCellMotion(o, model) : nullptr;
  if (o.calibrate) return calibrate(o, sets, model, motion, settings);

  CameraRigOptions rig;
  rig.arm = o.arm;
  if (o.urdf_file) rig.urdf = *o.urdf_file;
  rig.mesh_paths.assign(o.mesh_paths.begin(), o.mesh_paths.end());
  const bool show_progress = o.progress && isatty(STDERR_FILENO);
  std::vector<EvaluationRow> all_rows;
  nlohmann::json time_config = nlohmann::json::object();
  for (std::size_t d = 0; d < o.bin_delays.size(); ++d) {
    const double delay = o.bin_delays[d];
    const auto time_model = makeTimeModel(o, motion, delay, KinematicTimeModel::Parameters{}.sensing_s);
    const auto progress = [&](const EvaluationProgress& p) {
      if (!show_progress || (p.done % 50 != 0 && p.done != p.total)) return;
      std::cerr << "\rbusboy-eval: bin delay " << formatFixed(delay, 1) << " s: " << p.done << "/" << p.total
                << " episodes (" << (100 * p.done / p.total) << "%)" << (p.done == p.total ? "\n" : "") << std::flush;
    };
    KinematicTimeModel::Parameters overheads;
    overheads.bin_delay_s = delay;
    // Consolidate's objective and the optimum's, on the twin too.
    const TimeModelCost cost(*time_model, model, settings.noise, o.drop_penalty_s);
    EvaluationSettings with_cost = settings;
    with_cost.cost = &cost;
    // Every episode is a clearing run on the simulated cell: its actions executed by the twin's
    // arm and gripper (seeing the truth, or perceiving through the twin camera), or timed.
    const CellFactory twin_cells =
        o.perception ? perceivingTwinCells(motion, overheads, rig) : deviceCells(motion, overheads);
    std::vector<EvaluationRow> rows = o.devices == "twin" ? evaluate(sets, with_cost, model, twin_cells, progress)
                                                          : evaluate(sets, with_cost, model, *time_model, progress);
    for (EvaluationRow& r : rows) r.bin_delay_s = o.time_model == "kinematic" ? delay : 0.0;
    std::cout << (d == 0 ? "" : "\n") << "busboy-eval: " << o.scenes
              << (o.scene_file ? " runs" : " scenes per tier") << ", seed " << o.seed << ", noise "
              << (o.noise ? "on" : "off") << ", time model " << time_model->name();
    if (motion) std::cout << " (" << motion->robot().parameters().name << "), bin delay " << formatFixed(delay, 1) << " s each way";
    if (o.devices == "twin") std::cout << ", actions executed on the twin's devices";
    std::cout << ", drop penalty " << formatFixed(o.drop_penalty_s, 0) << " s";
    if (o.perception) std::cout << ", decisions from the perceived state of the twin camera's frames";
    std::cout << "\n\n" << markdownTable(rows, o.paper && delay == 0.0);
    if (o.noise && with_cost.optimum) {
      std::cout << "\nOpt. Time is the least expected time, with every failure's retry and "
                << formatFixed(o.drop_penalty_s, 0) << " s per dropped item priced in; a measured time leaves the "
                   "drops' cost out, so a policy that drops items can show a negative gap.\n";
    }
    if (const auto* k = dynamic_cast<const KinematicTimeModel*>(time_model.get())) {
      time_config = {{"sensing_s", k->parameters().sensing_s}, {"planning_s", k->parameters().planning_s},
                     {"arm", motion->robot().parameters().name}};
    }
    all_rows.insert(all_rows.end(), rows.begin(), rows.end());
    if (o.time_model == "simple") break;  // the simple model has no bin delay
  }
  nlohmann::json config;
  nlohmann::json tiers = nlohmann::json::array();
  for (const Tier t : o.tiers) tiers.push_back(toString(t));
  config["tiers"] = tiers;
  config["scene_file"] = o.scene_file ? nlohmann::json(*o.scene_file) : nlohmann::json(nullptr);
  config["policies"] = o.policies;
  config["scenes"] = o.scenes;
  config["seed"] = o.seed;
  config["noise"] = o.noise ? "on" : "off";
  config["noise_model"] = noiseJson(settings.noise);
  config["threads"] = settings.threads;
  config["time_model"] = o.time_model;
  config["time_model_parameters"] = time_config;
  config["bin_delays_s"] = o.bin_delays;
  config["drop_penalty_s"] = o.drop_penalty_s;
  config["devices"] = o.devices;
  config["perception"] = o.perception ? "on" : "off";
  if (o.json_file) writeFile(*o.json_file, evaluationJson(config, all_rows).dump(2) + "\n");
  if (o.csv_file) writeFile(*o.csv_file, evaluationCsv(all_rows));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const EvalParse parsed = parseEvalOptions(args);
  if (!parsed.error.empty()) {
    std::cerr << "busboy-eval: " << parsed.error << "\n";
    return 2;
  }
  if (parsed.options.help) {
    std::cout << evalHelpText();
    return 0;
  }
  if (parsed.options.version) {
    std::cout << "busboy-eval " << BUSBOY_VERSION << "\n";
    return 0;
  }
  setLogSink([](LogLevel level, std::string_view message) {
    if (level >= LogLevel::Warning) std::cerr << "busboy-eval: " << toString(level) << ": " << message << "\n";
  });
  try {
    return run(parsed.options);
  } catch (const std::exception& e) {
    std::cerr << "busboy-eval: " << e.what() << "\n";
    return 1;
  }
}
