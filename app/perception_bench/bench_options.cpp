#include "perception_bench/bench_options.h"

#include "cli/cell_option.h"
#include "cli/command_line.h"
#include "d455_artifacts.h"

namespace busboy {

std::string benchHelpText() {
  return "Usage: busboy-perception-bench [options]\n"
         "\n"
         "Renders scenes of the paper's tiers with the twin's D455, detects the table in each frame and\n"
         "scores the detection against the scene's truth: recall, precision, kind and fork/spoon accuracy,\n"
         "centre and utensil-angle errors, stacks right, and the detection time per frame (one thread).\n"
         "\n"
         "Options:\n"
         "  --tiers LIST     comma-separated tiers, or 'all' (default: all)\n"
         "  --scenes N       scenes per tier (default: 60; 300 over all tiers)\n"
         "  --seed S         the scenes' seed, as busboy-eval's (default: 1)\n"
         "  --noise on|off   the camera's noise (default: on)\n"
         "  --artifacts on|off  the D455's active-stereo artefacts: occlusion beside tall edges, the\n"
         "                   colour camera's offset (align), disparity quantisation, flying pixels, dropouts\n"
         "                   on metal, dark and steep surfaces, no reading on thin metal (default: on)\n"
         "  --without LIST   artefacts to switch off, comma-separated: occlusion, align, quantisation,\n"
         "                   flying, metal, dark, steep, thin (to see what each costs)\n"
         "  --utensils varied|plain  forks and spoons of three profiles and 0.15-0.21 m long, or the\n"
         "                   plain 0.17 m arched ones (default: varied)\n" +
         cli::cellHelp() +
         "  --failures DIR   write the frame folder of every scene with a mistake, and its mistakes\n"
         "  --json FILE      also write the figures as JSON\n"
         "  --no-progress    do not show progress on standard error\n"
         "  -h, --help       this help\n"
         "  --version        the version, the git revision and the resources' folder\n"
         "Exit status: 0, 1 when rendering or a file fails, 2 for bad options.\n";
}

BenchParse parseBenchOptions(const std::vector<std::string>& args) {
  BenchParse result;
  BenchOptions& o = result.options;
  cli::CommandLine line(o.help, o.version);
  line.option("--tiers", o.tiers, cli::tiers());
  line.option("--scenes", o.scenes, cli::count(1));
  line.option("--seed", o.seed, cli::seed());
  line.option("--noise", o.noise, cli::onOff());
  line.option("--artifacts", o.artifacts, cli::onOff());
  line.option("--without", o.without, cli::distinctNames("artefact", d455ArtifactNames()));
  std::string utensils = "varied";
  line.option("--utensils", utensils, cli::oneOf({"varied", "plain"}));
  line.option("--cell", o.cell_file);
  line.option("--failures", o.failures);
  line.option("--json", o.json);
  line.flag("--no-progress", o.progress, false);
  result.error = line.parse(args);
  o.varied_utensils = utensils == "varied";
  if (result.error.empty() && !o.help && !o.version && !o.without.empty() && !o.artifacts) {
    result.error = "--without: switches artefacts off one by one, so it needs --artifacts on";
  }
  return result;
}

}  // namespace busboy
