// busboy-eval: the batch evaluator. Runs policies over the paper's tiers (or one scene file) on
// the simulated cell and prints Table I.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "common/log.h"
#include "eval/eval_options.h"
#include "model/scene_file.h"
#include "sim/evaluation.h"
#include "sim/report.h"

namespace {

using namespace busboy;

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": write error");
}

nlohmann::json noiseJson(const NoiseModel& n) {
  return {{"stack_placement_sigma", n.stack_placement_sigma}, {"pull_end_sigma", n.pull_end_sigma},
          {"pull_rotation_sigma", n.pull_rotation_sigma}, {"grasp_failure_base", n.grasp_failure_base},
          {"grasp_failure_spread", n.grasp_failure_spread},
          {"grasp_failure_exponent", n.grasp_failure_exponent}, {"drop_share", n.drop_share},
          {"multi_grasp_slip", n.multi_grasp_slip}, {"utensil_slip", n.utensil_slip},
          {"nested_lift", n.nested_lift}};
}

int run(const EvalOptions& o) {
  const PlanningModel& model = defaultPlanningModel();
  std::vector<SceneSet> sets;
  if (o.scene_file) {
    SceneDocument doc = loadScene(*o.scene_file, model.cell);
    for (const std::string& w : doc.warnings) std::cerr << "busboy-eval: " << *o.scene_file << ": " << w << "\n";
    sets.push_back(repeatedScene(std::filesystem::path(*o.scene_file).stem().string(), doc.state,
                                 o.scenes, o.seed));
  } else {
    for (const Tier t : o.tiers) sets.push_back(generateTierScenes(t, o.scenes, o.seed, model.cell));
  }
  EvaluationSettings settings;
  settings.policies = o.policies;
  settings.noise = o.noise ? NoiseModel{} : NoiseModel::off();
  settings.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const SimpleTimeModel time_model;
  const bool show_progress = o.progress && isatty(STDERR_FILENO);
  const auto progress = [&](const EvaluationProgress& p) {
    if (!show_progress) return;
    if (p.done % 50 != 0 && p.done != p.total) return;
    std::cerr << "\rbusboy-eval: " << p.done << "/" << p.total << " episodes ("
              << (100 * p.done / p.total) << "%)" << (p.done == p.total ? "\n" : "") << std::flush;
  };
  const std::vector<EvaluationRow> rows = evaluate(sets, settings, model, time_model, progress);

  std::cout << "busboy-eval: " << o.scenes << (o.scene_file ? " runs" : " scenes per tier") << ", seed "
            << o.seed << ", noise " << (o.noise ? "on" : "off") << ", time model "
            << time_model.name() << "\n\n"
            << markdownTable(rows);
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
  config["time_model"] = time_model.name();
  if (o.json_file) writeFile(*o.json_file, evaluationJson(config, rows).dump(2) + "\n");
  if (o.csv_file) writeFile(*o.csv_file, evaluationCsv(rows));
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
