// busboy-eval: the batch evaluator. Runs policies over the paper's tiers (or one scene file) on
// the simulated cell and prints Table I, once per bin delay; runs a shard of the scenes, or
// merges shards' outputs into the one table; writes the episodes into the run database.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/build_info.h"
#include "cli/cell_option.h"
#include "common/format.h"
#include "common/log.h"
#include "eval/batch_log.h"
#include "eval/eval_options.h"
#include "eval/eval_report.h"
#include "eval/eval_scenes.h"
#include "eval/shard_merge.h"
#include "kinematics/urdf_robot.h"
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

std::shared_ptr<const CellMotion> loadCellMotion(const EvalOptions& o, const cli::ToolCell& cell,
                                                 const PlanningModel& model) {
  UrdfRobot robot = loadCellRobot(
      cell.file.arm, o.urdf_file ? std::filesystem::path(*o.urdf_file) : std::filesystem::path(),
      {o.mesh_paths.begin(), o.mesh_paths.end()});
  cli::placeRobot(robot, cell);
  return std::make_shared<CellMotion>(std::move(robot.model), model.cell);
}

std::unique_ptr<TimeModel> makeTimeModel(const EvalOptions& o,
                                         const std::shared_ptr<const CellMotion>& motion,
                                         double bin_delay, double sensing_s) {
  if (o.time_model == "simple") return std::make_unique<SimpleTimeModel>();
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = bin_delay;
  p.sensing_s = sensing_s;
  return std::make_unique<KinematicTimeModel>(motion, p);
}

int calibrate(const EvalOptions& o, const std::vector<SceneSet>& sets, const PlanningModel& model,
              const std::shared_ptr<const CellMotion>& motion, EvaluationSettings settings) {
  const Calibration c = calibrateOnRandom(sets, std::move(settings), model, motion);
  const KinematicTimeModel::Parameters p;  // the fit's own, sensing_s aside
  std::cout << "busboy-eval: calibration of the per-action overhead on Random, " << o.scenes
            << " scenes per tier, seed " << o.seed << ", noise " << (o.noise ? "on" : "off")
            << "\n\n"
            << "planning_s = " << formatFixed(p.planning_s, 2)
            << " s (fixed), fitted sensing_s = " << formatFixed(c.overhead_s, 3)
            << " s; largest error " << formatFixed(100.0 * c.worst_error, 1)
            << "%\n\n| Tier | Predicted (s) | Paper (s) | Error |\n|---|---:|---:|---:|\n";
  for (const CalibratedTier& t : c.tiers) {
    std::cout << "| " << t.tier << " | " << formatFixed(t.predicted_s, 1) << " | "
              << formatFixed(t.paper_s, 1) << " | " << formatFixed(100.0 * t.relative_error, 1)
              << "% |\n";
  }
  return 0;
}

nlohmann::json evaluationConfig(const EvalOptions& o, const EvaluationSettings& settings) {
  nlohmann::json config;
  nlohmann::json tiers = nlohmann::json::array();
  for (const Tier t : o.tiers) tiers.push_back(toString(t));
  config["tiers"] = tiers;
  config["scene_file"] = o.scene_file ? nlohmann::json(*o.scene_file) : nlohmann::json(nullptr);
  config["cell_file"] = o.cell_file ? nlohmann::json(*o.cell_file) : nlohmann::json(nullptr);
  config["policies"] = o.policies;
  config["scenes"] = o.scenes;
  config["seed"] = o.seed;
  config["noise"] = o.noise ? "on" : "off";
  config["noise_model"] = noiseJson(settings.noise);
  config["threads"] = settings.threads;
  config["time_model"] = o.time_model;
  config["time_model_parameters"] = nlohmann::json::object();
  config["bin_delays_s"] = o.bin_delays;
  config["drop_penalty_s"] = o.drop_penalty_s;
  config["devices"] = o.devices;
  config["perception"] = o.perception ? "on" : "off";
  config["shard"] = o.shard ? nlohmann::json{{"index", o.shard->index}, {"count", o.shard->count}}
                            : nlohmann::json(nullptr);
  // Shards of one evaluation are merged only when the same build ran them.
  config["busboy"] = {{"version", cli::version()}, {"git_revision", cli::gitRevision()}};
  return config;
}

// The episodes of one bin delay's evaluation, their scenes named as in the whole run.
void addReports(Evaluation& evaluation, const EvalScenes& scenes,
                const EvaluationSettings& settings, double delay,
                std::vector<EpisodeReport>& reports) {
  for (EpisodeResult& r : evaluation.episodes) {
    reports.push_back(EpisodeReport{delay, scenes.sets[r.set].label, scenes.indices[r.set][r.scene],
                                    settings.policies[r.policy], r.seed, std::move(r.metrics),
                                    r.optimal_time_s, r.optimal_trips});
  }
}

int run(const EvalOptions& o) {
  const cli::ToolCell cell = cli::loadToolCell(o.cell_file, o.arm);
  const PlanningModel model = makePlanningModel(cell.file.cell);
  const EvalScenes scenes = evalScenes(o, model.cell);
  const std::vector<SceneSet>& sets = scenes.sets;
  EvaluationSettings settings;
  settings.policies = o.policies;
  settings.noise = o.noise ? NoiseModel{} : NoiseModel::off();
  settings.threads = o.threads > 0
                         ? o.threads
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // The database keeps every action; evaluate() drops their table states, which would not fit.
  settings.episode.record_actions = o.db_file.has_value();
  const std::shared_ptr<const CellMotion> motion =
      o.time_model == "kinematic" ? loadCellMotion(o, cell, model) : nullptr;
  if (o.calibrate) return calibrate(o, sets, model, motion, settings);

  CameraRigOptions rig;
  rig.arm = cell.file.arm;
  rig.intrinsics = cell.file.intrinsics;
  rig.camera_to_table = cell.file.camera_to_table;
  if (o.urdf_file) rig.urdf = *o.urdf_file;
  rig.mesh_paths.assign(o.mesh_paths.begin(), o.mesh_paths.end());
  const bool show_progress = o.progress && isatty(STDERR_FILENO);
  nlohmann::json config = evaluationConfig(o, settings);
  std::vector<EvaluationRow> all_rows;
  std::vector<EpisodeReport> episodes;
  for (std::size_t d = 0; d < o.bin_delays.size(); ++d) {
    const double delay = o.bin_delays[d];
    const auto time_model =
        makeTimeModel(o, motion, delay, KinematicTimeModel::Parameters{}.sensing_s);
    const auto progress = [&](const EvaluationProgress& p) {
      if (!show_progress || (p.done % 50 != 0 && p.done != p.total)) return;
      std::cerr << "\rbusboy-eval: bin delay " << formatFixed(delay, 1) << " s: " << p.done << "/"
                << p.total << " episodes (" << (100 * p.done / p.total) << "%)"
                << (p.done == p.total ? "\n" : "") << std::flush;
    };
    KinematicTimeModel::Parameters overheads;
    overheads.bin_delay_s = delay;
    // Consolidate's objective and the optimum's, on the twin too.
    const TimeModelCost cost(*time_model, model, settings.noise, o.drop_penalty_s);
    EvaluationSettings with_cost = settings;
    with_cost.cost = &cost;
    // Every episode is a clearing run on the simulated cell: its actions executed by the twin's
    // arm and gripper (seeing the truth, or perceiving through the twin camera), or timed.
    const CellFactory twin_cells = o.perception
                                       ? perceivingTwinCells(motion, overheads, rig, model.cell)
                                       : deviceCells(motion, overheads);
    Evaluation evaluation = o.devices == "twin"
                                ? evaluateEpisodes(sets, with_cost, model, twin_cells, progress)
                                : evaluateEpisodes(sets, with_cost, model, *time_model, progress);
    const double table_delay =
        o.time_model == "kinematic" ? delay : 0.0;  // the simple model has none
    for (EvaluationRow& r : evaluation.rows) r.bin_delay_s = table_delay;
    if (const auto* k = dynamic_cast<const KinematicTimeModel*>(time_model.get())) {
      config["time_model_parameters"] = {{"sensing_s", k->parameters().sensing_s},
                                         {"planning_s", k->parameters().planning_s},
                                         {"arm", motion->robot().parameters().name}};
    }
    std::cout << (d == 0 ? "" : "\n") << tableReport(config, table_delay, evaluation.rows, o.paper);
    all_rows.insert(all_rows.end(), evaluation.rows.begin(), evaluation.rows.end());
    addReports(evaluation, scenes, settings, table_delay, episodes);
    if (o.time_model == "simple") break;  // the simple model has no bin delay
  }
  if (o.json_file)
    writeFile(*o.json_file, evaluationDocument(config, all_rows, episodes).dump(2) + "\n");
  if (o.csv_file) writeFile(*o.csv_file, evaluationCsv(all_rows));
  if (o.db_file) logEpisodes(*o.db_file, config, episodes, scenesOf(scenes));
  return 0;
}

// --merge: the shards' files made one evaluation, printed and written like the unsharded run.
int merge(const EvalOptions& o) {
  std::vector<ShardInput> inputs;
  for (const std::string& file : o.merge_inputs) {
    std::error_code ec;
    if (o.db_file && std::filesystem::equivalent(*o.db_file, file, ec)) {
      throw std::runtime_error("--db " + *o.db_file +
                               " is one of the files to merge; give another database");
    }
    if (!isRunDatabase(file)) {
      inputs.push_back(readShardJson(file));
    } else if (std::optional<ShardInput> input = readShardDatabase(file)) {
      inputs.push_back(std::move(*input));
    } else {
      log(LogLevel::Warning, file + " holds no batch runs: taken for a shard that held no scenes");
    }
  }
  if (inputs.empty()) throw std::runtime_error("none of the files to merge holds a batch run");
  const MergedEvaluation merged = mergeShards(std::move(inputs), o.partial);
  if (!merged.missing_shards.empty()) {
    std::string missing;
    for (const int k : merged.missing_shards)
      missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    std::cout << "busboy-eval: --partial: without shard"
              << (merged.missing_shards.size() > 1 ? "s " : " ") << missing << " of "
              << merged.shard_count << "; the table has the other shards' scenes only\n\n";
  }
  std::cout << tablesReport(merged.config, merged.rows, o.paper);
  if (o.json_file)
    writeFile(*o.json_file,
              evaluationDocument(merged.config, merged.rows, merged.episodes).dump(2) + "\n");
  if (o.csv_file) writeFile(*o.csv_file, evaluationCsv(merged.rows));
  if (o.db_file) {
    // The scenes are regenerated in the cell the shards ran in.
    const nlohmann::json& cell_file = merged.config.value("cell_file", nlohmann::json());
    const cli::ToolCell cell = cli::loadToolCell(
        cell_file.is_string() ? std::optional(cell_file.get<std::string>()) : std::nullopt);
    logMerged(*o.db_file, merged, scenesOfConfig(merged.config, cell.file.cell));
  }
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
    std::cout << cli::versionText("busboy-eval");
    return 0;
  }
  setLogSink([](LogLevel level, std::string_view message) {
    if (level >= LogLevel::Warning)
      std::cerr << "busboy-eval: " << toString(level) << ": " << message << "\n";
  });
  try {
    return parsed.options.merge_inputs.empty() ? run(parsed.options) : merge(parsed.options);
  } catch (const std::exception& e) {
    std::cerr << "busboy-eval: " << e.what() << "\n";
    return 1;
  }
}
