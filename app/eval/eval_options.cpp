#include "eval/eval_options.h"

#include <set>

#include "cli/lists.h"
#include "cli/numbers.h"
#include "planning/policy.h"

namespace busboy {

std::string evalHelpText() {
  return "Usage: busboy-eval [options]\n"
         "\n"
         "Runs table-clearing policies over generated scenes on the simulated cell and prints the\n"
         "paper's Table I (time, objects per trip, failures, ratios against Random) as Markdown.\n"
         "\n"
         "Options:\n"
         "  --tiers LIST       tiers to run, comma-separated, or 'all' (default: all)\n"
         "                     tiers: " + tierList() + ", and banquet (60 items on a 2.4 x\n"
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
         "  --arm ARM          ur5 (default) or ur5e: which cell URDF the kinematic model loads\n"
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
         "  --json FILE        also write the rows and the configuration as JSON\n"
         "  --csv FILE         also write the rows as CSV\n"
         "  --no-progress      do not show progress on standard error\n"
         "  --version          print the version and exit\n"
         "  -h, --help         print this help and exit\n"
         "\n"
         "Exit status: 0 on success, 1 when a run or a file fails, 2 for bad options.\n";
}

EvalParse parseEvalOptions(const std::vector<std::string>& args) {
  EvalParse result;
  EvalOptions& o = result.options;
  bool tiers_given = false;
  const auto fail = [&](std::string message) {
    result.error = std::move(message);
    return result;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (arg == "-h" || arg == "--help") {
      o.help = true;
    } else if (arg == "--version") {
      o.version = true;
    } else if (arg == "--no-progress") {
      o.progress = false;
    } else if (arg == "--calibrate") {
      o.calibrate = true;
    } else if (arg == "--paper") {
      o.paper = true;
    } else if (arg == "--tiers" || arg == "--policies" || arg == "--scenes" || arg == "--seed" ||
               arg == "--noise" || arg == "--scene" || arg == "--threads" || arg == "--json" ||
               arg == "--csv" || arg == "--time-model" || arg == "--bin-delay" || arg == "--arm" || arg == "--drop-penalty" ||
               arg == "--urdf" || arg == "--mesh-path" || arg == "--devices" || arg == "--perception") {
      const auto v = value();
      if (!v) return fail(arg + " needs a value (see --help)");
      if (arg == "--tiers") {
        tiers_given = true;
        std::string error;
        const auto tiers = parseTierList("--tiers", *v, error);
        if (!tiers) return fail(error);
        o.tiers = *tiers;
      } else if (arg == "--policies") {
        o.policies.clear();
        std::set<std::string> seen;
        for (const std::string& name : splitList(*v)) {
          bool known = false;
          for (const auto p : policyNames()) known = known || p == name;
          if (!known) return fail("--policies: unknown policy '" + name + "' (expected random, pull, stack or consolidate)");
          if (!seen.insert(name).second) return fail("--policies: '" + name + "' is listed twice");
          o.policies.push_back(name);
        }
      } else if (arg == "--scenes") {
        if (!parseNumber(*v, o.scenes) || o.scenes < 1) {
          return fail("--scenes: expected a whole number of at least 1, got '" + *v + "'");
        }
      } else if (arg == "--seed") {
        if (!parseNumber(*v, o.seed)) return fail("--seed: expected a non-negative whole number, got '" + *v + "'");
      } else if (arg == "--noise") {
        if (*v != "on" && *v != "off") return fail("--noise: expected on or off, got '" + *v + "'");
        o.noise = *v == "on";
      } else if (arg == "--scene") {
        o.scene_file = *v;
      } else if (arg == "--threads") {
        if (!parseNumber(*v, o.threads) || o.threads < 1) {
          return fail("--threads: expected a whole number of at least 1, got '" + *v + "'");
        }
      } else if (arg == "--json") {
        o.json_file = *v;
      } else if (arg == "--time-model") {
        if (*v != "kinematic" && *v != "simple") {
          return fail("--time-model: expected kinematic or simple, got '" + *v + "'");
        }
        o.time_model = *v;
      } else if (arg == "--bin-delay") {
        o.bin_delays.clear();
        for (const std::string& item : splitList(*v)) {
          double delay = 0.0;
          if (!parseNumber(item, delay) || !(delay >= 0.0) || delay > 3600.0) {
            return fail("--bin-delay: expected seconds from 0 to 3600, got '" + item + "'");
          }
          o.bin_delays.push_back(delay);
        }
      } else if (arg == "--drop-penalty") {
        if (!parseNumber(*v, o.drop_penalty_s) || !(o.drop_penalty_s >= 0.0) || o.drop_penalty_s > 3600.0) {
          return fail("--drop-penalty: expected seconds from 0 to 3600, got '" + *v + "'");
        }
      } else if (arg == "--arm") {
        if (*v != "ur5" && *v != "ur5e") return fail("--arm: expected ur5 or ur5e, got '" + *v + "'");
        o.arm = *v;
      } else if (arg == "--devices") {
        if (*v != "direct" && *v != "twin") return fail("--devices: expected direct or twin, got '" + *v + "'");
        o.devices = *v;
      } else if (arg == "--perception") {
        if (*v != "on" && *v != "off") return fail("--perception: expected on or off, got '" + *v + "'");
        o.perception = *v == "on";
      } else if (arg == "--urdf") {
        o.urdf_file = *v;
      } else if (arg == "--mesh-path") {
        o.mesh_paths.push_back(*v);
      } else {
        o.csv_file = *v;
      }
    } else {
      return fail("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (o.scene_file && tiers_given) return fail("--scene and --tiers exclude each other");
  if (o.devices == "twin" && o.time_model != "kinematic") return fail("--devices twin needs --time-model kinematic");
  if (o.perception && o.devices != "twin") return fail("--perception on needs --devices twin (the camera is the twin's)");
  for (const Tier t : o.tiers) {
    if (t == Tier::Banquet && o.time_model != "simple") {
      return fail("--tiers banquet needs --time-model simple (the arm cannot reach a 2.4 m table)");
    }
  }
  if (o.calibrate && o.time_model != "kinematic") return fail("--calibrate needs --time-model kinematic");
  if (o.calibrate && o.scene_file) return fail("--calibrate runs on the paper's tiers, not on --scene");
  if (!o.scene_file && !tiers_given) o.tiers.assign(allTiers().begin(), allTiers().end());
  return result;
}

}  // namespace busboy
