// busboy-perception-bench: the detector's accuracy and speed on rendered scenes of the paper's
// tiers, with the camera's noise, against the scenes' truth.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "camera_rig.h"
#include "cli/build_info.h"
#include "cli/cell_option.h"
#include "common/format.h"
#include "perception/detection_score.h"
#include "perception/item_detector.h"
#include "perception_bench/bench_options.h"
#include "sim/evaluation.h"

namespace {

using namespace busboy;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct TierFigures {
  std::string tier;
  int scenes = 0;
  DetectionScore score;
  std::vector<double> detect_ms;
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double largest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

std::string percent(double x) { return formatFixed(100.0 * x, 2) + "%"; }

void printRow(const TierFigures& f) {
  const DetectionScore& s = f.score;
  std::cout << "| " << f.tier << " | " << f.scenes << " | " << s.true_items << " | "
            << percent(s.recall()) << " | " << percent(s.precision()) << " | "
            << percent(s.kindAccuracy()) << " | " << percent(s.variantAccuracy()) << " | "
            << formatFixed(1000.0 * mean(s.centre_errors), 2) << " | "
            << formatFixed(1000.0 * largest(s.centre_errors), 2) << " | "
            << formatFixed(largest(s.angle_errors) * 180.0 / std::numbers::pi, 2) << " | "
            << s.stacks_right << "/" << s.true_stacks << " (" << percent(s.stackAccuracy())
            << ") | " << percent(s.stackExactAccuracy()) << " | "
            << formatFixed(median(f.detect_ms), 2) << " |\n";
}

nlohmann::json figuresJson(const TierFigures& f) {
  const DetectionScore& s = f.score;
  return {{"tier", f.tier},
          {"scenes", f.scenes},
          {"items", s.true_items},
          {"recall", s.recall()},
          {"precision", s.precision()},
          {"kind_accuracy", s.kindAccuracy()},
          {"variant_accuracy", s.variantAccuracy()},
          {"centre_error_mean_m", mean(s.centre_errors)},
          {"centre_error_max_m", largest(s.centre_errors)},
          {"angle_error_max_rad", largest(s.angle_errors)},
          {"stacks", s.true_stacks},
          {"stacks_right", s.stacks_right},
          {"stacks_exact", s.stacks_exact},
          {"detect_ms_median", median(f.detect_ms)},
          {"mistakes", s.mistakes},
          {"by_kind", [&] {
             nlohmann::json kinds;
             for (const Kind kind : {Kind::Cup, Kind::Bowl, Kind::Utensil}) {
               kinds[std::string(toString(kind))] = {
                   {"items", s.true_of_kind[static_cast<std::size_t>(kind)]},
                   {"recall", s.recall(kind)},
                   {"precision", s.precision(kind)}};
             }
             return kinds;
           }()}};
}

int run(const BenchOptions& o) {
  const cli::ToolCell cell = cli::loadToolCell(o.cell_file);
  CameraRigOptions rig_options;
  rig_options.arm = cell.file.arm;
  rig_options.intrinsics = cell.file.intrinsics;
  rig_options.camera_to_table = cell.file.camera_to_table;
  rig_options.noise = o.noise;
  rig_options.artifacts.enabled = o.artifacts;
  for (const std::string& name : o.without) switchOff(rig_options.artifacts, name);
  CameraRig rig(rig_options, cell.file.cell);
  const bool progress = o.progress && isatty(STDERR_FILENO);
  std::vector<TierFigures> tiers;
  TierFigures total;
  total.tier = "all";
  const int frames = o.scenes * static_cast<int>(o.tiers.size());
  int done = 0;
  for (const Tier t : o.tiers) {
    const SceneSet set = generateTierScenes(t, o.scenes, o.seed, cell.file.cell);
    TierFigures f;
    f.tier = set.label;
    f.scenes = o.scenes;
    for (std::size_t i = 0; i < set.scenes.size(); ++i) {
      Rng rng(mixSeed(set.seeds[i], "camera"));
      if (o.varied_utensils) rig.setUtensilShapeSeed(mixSeed(set.seeds[i], "utensils"));
      const RgbdFrame frame = rig.shoot(set.scenes[i], rng);
      const auto t0 = std::chrono::steady_clock::now();
      const Detection d = detectItems(frame, cell.file.cell);
      f.detect_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      DetectionScore s = scoreDetection(set.scenes[i], d.state);
      for (std::string& m : s.mistakes) m = set.label + " scene " + std::to_string(i) + ": " + m;
      if (o.failures && !s.mistakes.empty()) {
        const std::filesystem::path dir =
            std::filesystem::path(*o.failures) / (set.label + "-" + std::to_string(i));
        writeFrame(dir, frame, &set.scenes[i], cell.file.cell.tableware);
        std::ofstream(dir / "mistakes.txt") << [&] {
          std::string text;
          for (const std::string& m : s.mistakes) text += m + "\n";
          return text;
        }();
      }
      f.score.add(s);
      if (progress)
        std::cerr << "\rbusboy-perception-bench: " << ++done << "/" << frames << " frames"
                  << std::flush;
    }
    total.scenes += f.scenes;
    total.score.add(f.score);
    total.detect_ms.insert(total.detect_ms.end(), f.detect_ms.begin(), f.detect_ms.end());
    tiers.push_back(std::move(f));
  }
  if (progress) std::cerr << "\n";
  std::cout
      << "busboy-perception-bench: " << o.scenes << " scenes per tier, seed " << o.seed
      << ", camera noise " << (o.noise ? "on" : "off") << ", D455 artefacts "
      << (o.artifacts ? "on" : "off") <<
      [&] {
        std::string off;
        for (const std::string& name : o.without) off += (off.empty() ? " (without " : ", ") + name;
        return off.empty() ? off : off + ")";
      }()
      << ", utensils " << (o.varied_utensils ? "varied" : "plain") << "\n\n"
      << "| Tier | Scenes | Items | Recall | Precision | Kind | Fork/spoon | Centre mean (mm) | Centre max (mm) "
         "| Angle max (deg) | Stacks right | Stacks with fork/spoon right | Detect median (ms) |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const TierFigures& f : tiers) printRow(f);
  printRow(total);
  std::cout
      << "\nBy kind, all tiers:\n\n| Kind | Items | Recall | Precision |\n|---|---:|---:|---:|\n";
  for (const Kind kind : {Kind::Cup, Kind::Bowl, Kind::Utensil}) {
    const auto k = static_cast<std::size_t>(kind);
    std::cout << "| " << toString(kind) << " | " << total.score.true_of_kind[k] << " | "
              << percent(total.score.recall(kind)) << " | " << percent(total.score.precision(kind))
              << " |\n";
  }
  std::cout
      << "\nTargets (with the D455's artefacts and varied utensils): recall and precision >= 99% for each kind, "
         "kind (cup, bowl, utensil) >= 99%, fork/spoon >= 97%, centre mean <= 3 mm, stacks right (their kinds "
         "bottom to top) >= 95%; detection <= 20 ms per frame (median, one thread).\n";
  if (!total.score.mistakes.empty()) {
    std::cout << "\nMistakes (" << total.score.mistakes.size() << "):\n";
    for (const std::string& m : total.score.mistakes) std::cout << "- " << m << "\n";
  }
  if (o.json) {
    nlohmann::json j = {{"seed", o.seed},
                        {"scenes_per_tier", o.scenes},
                        {"noise", o.noise},
                        {"artifacts", o.artifacts},
                        {"without", o.without},
                        {"varied_utensils", o.varied_utensils},
                        {"total", figuresJson(total)}};
    for (const TierFigures& f : tiers) j["tiers"].push_back(figuresJson(f));
    std::ofstream out(*o.json);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error(*o.json + ": cannot write");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const BenchParse parsed = parseBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed.error.empty()) {
    std::cerr << "busboy-perception-bench: " << parsed.error << "\n";
    return 2;
  }
  if (parsed.options.help) {
    std::cout << benchHelpText();
    return 0;
  }
  if (parsed.options.version) {
    std::cout << cli::versionText("busboy-perception-bench");
    return 0;
  }
  try {
    return run(parsed.options);
  } catch (const std::exception& e) {
    std::cerr << "busboy-perception-bench: " << e.what() << "\n";
    return 1;
  }
}
