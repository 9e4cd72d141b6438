#include "eval/eval_options.h"

#include "cli/cell_option.h"
#include "cli/command_line.h"
#include "cli/lists.h"
#include "cli/numbers.h"
#include "planning/policy.h"

namespace busboy {
namespace {

// "K/N" with whole numbers 1 <= K <= N.
cli::Reader<Shard> shardKOfN() {
  return [](const std::string& given) {
    const std::size_t slash = given.find('/');
    Shard shard;
    if (slash == std::string::npos || !parseNumber(given.substr(0, slash), shard.index) ||
        !parseNumber(given.substr(slash + 1), shard.count) || shard.index < 1 ||
        shard.index > shard.count) {
      return cli::Reading<Shard>::refused(
          cli::expected("K/N with whole numbers 1 <= K <= N", given));
    }
    return cli::Reading<Shard>::accepted(shard);
  };
}

struct MergeSplit {
  std::vector<std::string> rest;    // the line without the inputs, --merge itself kept
  std::vector<std::string> inputs;  // the files given after --merge
};

// "--merge A.json B.json ...": the arguments after --merge, up to the next one that starts with
// a dash, are its inputs. CommandLine takes one value per option, so they come off the line
// before it reads the rest; --merge stays on it as a flag, worded like any other when repeated.
MergeSplit takeMergeInputs(const std::vector<std::string>& args) {
  MergeSplit split;
  bool taking = false;
  bool options_ended = false;  // after "--" nothing is an option, --merge included
  for (const std::string& arg : args) {
    const bool option_like = !options_ended && !arg.empty() && arg.front() == '-';
    if (taking && !option_like) {
      split.inputs.push_back(arg);
      continue;
    }
    taking = !options_ended && arg == "--merge";
    if (arg == "--") options_ended = true;
    split.rest.push_back(arg);
  }
  return split;
}

// What a run is configured with; a merge takes the configuration from its inputs.
constexpr const char* kRunOptions[] = {
    "--tiers",     "--scene",      "--policies",   "--scenes",       "--seed",  "--noise",
    "--threads",   "--time-model", "--bin-delay",  "--drop-penalty", "--arm",   "--urdf",
    "--mesh-path", "--devices",    "--perception", "--calibrate",    "--shard", "--cell"};

}  // namespace

std::string evalHelpText() {
  return "Usage: busboy-eval [options]\n"
         "       busboy-eval --merge FILE... [--json FILE] [--csv FILE] [--db FILE] [--partial]\n"
         "\n"
         "Runs table-clearing policies over generated scenes on the simulated cell and prints the\n"
         "paper's Table I (time, objects per trip, failures, ratios against Random) as Markdown.\n"
         "\n"
         "Options:\n"
         "  --tiers LIST       tiers to run, comma-separated, or 'all' (default: all)\n"
         "                     tiers: " +
         tierList() +
         ", and banquet (60 items on a 2.4 x\n"
         "                     0.9 m table, beyond the arm's reach: needs --time-model simple)\n"
         "  --scene FILE       run on one scene file instead of generated tiers\n"
         "  --policies LIST    policies, comma-separated: random, pull, stack, consolidate\n"
         "                     (default: random,pull,stack)\n"
         "  --scenes N         scenes per tier, or runs of --scene FILE (default: 100)\n"
         "  --seed S           seed of the scenes, the policies and the noise (default: 1)\n"
         "  --noise on|off     outcome noise; off makes every action succeed as planned (default: on)\n"
         "  --threads N        worker threads (default: one per hardware thread)\n"
         "  --time-model M     kinematic (UR5 motion, default) or simple (fixed durations)\n"
         "  --bin-delay LIST   seconds added each way to the bin, comma-separated; a table for\n"
         "                     each value (default: 0; the paper's appendix uses 0,3,5)\n"
         "  --drop-penalty S   seconds the consolidate policy and the optimum charge for an item\n"
         "                     dropped off the table (someone has to pick it up; default: 60)\n"
         "  --arm ARM          ur5 (default) or ur5e: which cell URDF the kinematic model loads;\n"
         "                     with --cell, the file's robot.arm\n" +
         cli::cellHelp() +
         "                     (busboy-eval: its sizes, arm, base and tool offset; the twin camera\n"
         "                     of --perception on stays the design's overhead D455)\n"
         "  --urdf FILE        load this URDF instead of the project's cell\n"
         "  --mesh-path DIR    where package:// and relative mesh paths resolve (repeatable)\n"
         "  --devices D        direct (the time model, default) or twin: every action executed on\n"
         "                     the twin's simulated arm and gripper through the executor\n"
         "  --perception P     off (default: policies see the true state) or on: every decision\n"
         "                     made from the state detected in the twin camera's latest frame\n"
         "                     (needs --devices twin)\n"
         "  --paper            show the paper's Table I time and OpT beside each row\n"
         "  --calibrate        fit the per-action sensing overhead to the paper's Random times\n"
         "                     and print the fit (runs Random on the paper's tiers)\n"
         "  --shard K/N        run only shard K of N (1 <= K <= N): the scenes (or runs of --scene)\n"
         "                     whose index i has i mod N = K - 1, each with the seed it has in the\n"
         "                     whole run, so the N shards' episodes are the unsharded run's\n"
         "  --db FILE          also write every episode into the run database FILE (created if\n"
         "                     missing) as a batch run, with this evaluation's configuration\n"
         "  --merge FILE...    run nothing: read one evaluation's shards, their --json files or\n"
         "                     their --db databases (the files after --merge, up to the next\n"
         "                     option), print their one table and write it with --json, --csv and\n"
         "                     --db (a database's runs are copied with their actions; JSON keeps\n"
         "                     no actions); every shard 1..N must be there once, and the files must\n"
         "                     agree on everything but the shard\n"
         "  --partial          with --merge, merge the shards that are there when some are missing\n"
         "  --json FILE        also write the rows, every episode and the configuration as JSON\n"
         "  --csv FILE         also write the rows as CSV\n"
         "  --no-progress      do not show progress on standard error\n"
         "  -h, --help         print this help and exit\n"
         "  --version          print the version, the git revision and the resources' folder, and exit\n"
         "\n"
         "Exit status: 0 on success, 1 when a run or a file fails, 2 for bad options.\n";
}

EvalParse parseEvalOptions(const std::vector<std::string>& args) {
  EvalParse result;
  EvalOptions& o = result.options;
  MergeSplit split = takeMergeInputs(args);
  o.merge_inputs = std::move(split.inputs);
  bool merge = false;
  cli::CommandLine line(o.help, o.version);
  line.flag("--merge", merge);
  line.flag("--partial", o.partial);
  line.flag("--no-progress", o.progress, false);
  line.flag("--calibrate", o.calibrate);
  line.flag("--paper", o.paper);
  line.option("--tiers", o.tiers, cli::tiers());
  line.option("--scene", o.scene_file);
  line.option("--cell", o.cell_file);
  line.option("--policies", o.policies, cli::distinctNames("policy", policyNames()));
  line.option("--scenes", o.scenes, cli::count(1));
  line.option("--seed", o.seed, cli::seed());
  line.option("--noise", o.noise, cli::onOff());
  line.option("--threads", o.threads, cli::count(1));
  line.option("--time-model", o.time_model, cli::oneOf({"kinematic", "simple"}));
  line.option("--bin-delay", o.bin_delays, cli::listOf(cli::seconds(3600)));
  line.option("--drop-penalty", o.drop_penalty_s, cli::seconds(3600));
  line.option("--arm", o.arm, cli::oneOf({"ur5", "ur5e"}));
  line.option("--urdf", o.urdf_file);
  line.repeatable("--mesh-path", o.mesh_paths);
  line.option("--devices", o.devices, cli::oneOf({"direct", "twin"}));
  line.option("--perception", o.perception, cli::onOff());
  line.option("--shard", o.shard, shardKOfN());
  line.option("--db", o.db_file);
  line.option("--json", o.json_file);
  line.option("--csv", o.csv_file);
  const auto fail = [&](std::string message) {
    result.error = std::move(message);
    return result;
  };
  if (std::string error = line.parse(split.rest); !error.empty()) return fail(std::move(error));
  if (o.help || o.version) return result;
  if (merge) {
    if (o.merge_inputs.empty()) return fail("--merge needs the files to merge (see --help)");
    for (const char* option : kRunOptions) {
      if (line.given(option))
        return fail(std::string(option) +
                    " does not go with --merge (the files hold their configuration)");
    }
    return result;
  }
  if (o.partial) return fail("--partial needs --merge");
  if (std::string error = cli::armBesideCell(line.given("--arm"), line.given("--cell"));
      !error.empty()) {
    return fail(std::move(error));
  }
  const bool tiers_given = line.given("--tiers");
  if (o.scene_file && tiers_given) return fail("--scene and --tiers exclude each other");
  if (o.devices == "twin" && o.time_model != "kinematic")
    return fail("--devices twin needs --time-model kinematic");
  if (o.perception && o.devices != "twin")
    return fail("--perception on needs --devices twin (the camera is the twin's)");
  for (const Tier t : o.tiers) {
    if (t == Tier::Banquet && o.time_model != "simple") {
      return fail("--tiers banquet needs --time-model simple (the arm cannot reach a 2.4 m table)");
    }
  }
  if (o.calibrate && o.time_model != "kinematic")
    return fail("--calibrate needs --time-model kinematic");
  if (o.calibrate && o.scene_file)
    return fail("--calibrate runs on the paper's tiers, not on --scene");
  if (o.calibrate && o.shard) return fail("--calibrate runs every scene, not a --shard");
  if (o.calibrate && o.db_file) return fail("--calibrate writes no episodes, so no --db");
  if (!o.scene_file && !tiers_given) o.tiers.assign(allTiers().begin(), allTiers().end());
  return result;
}

}  // namespace busboy
