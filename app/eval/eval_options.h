// Command-line options of busboy-eval, parsed without side effects so they can be tested.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/tiers.h"

namespace busboy {

// One of N disjoint slices of an evaluation's scenes: shard K (1-based) of N holds the scenes
// (or runs of a scene file) whose index i has i mod N == K - 1, with the seeds they have in the
// whole run, so the shards' episodes together are the unsharded run's, row for row.
struct Shard {
  int index = 1;  // K, 1 <= K <= count
  int count = 1;  // N

  bool holds(int scene) const { return scene % count == index - 1; }
  bool operator==(const Shard&) const = default;
};

struct EvalOptions {
  std::vector<Tier> tiers;  // empty when a scene file is given
  std::optional<std::string> scene_file;
  std::optional<std::string> cell_file;  // --cell: the cell file; default the design's cell
  std::vector<std::string> policies{"random", "pull", "stack"};
  int scenes = 100;
  std::uint64_t seed = 1;
  bool noise = true;
  int threads = 0;                       // 0: one per hardware thread
  std::string time_model = "kinematic";  // or "simple"
  std::vector<double> bin_delays{0.0};   // seconds each way to the bin; one table per value
  double drop_penalty_s = 60.0;          // consolidate's price of an item dropped off the table
  std::string arm = "ur5";               // or "ur5e"
  std::optional<std::string> urdf_file;  // instead of the project's cell URDF for `arm`
  std::vector<std::string> mesh_paths;   // where package:// and relative mesh paths resolve
  std::string devices = "direct";        // or "twin": episodes through the simulated devices
  bool perception = false;               // policies see the detected state of rendered frames
  bool calibrate = false;                // fit the per-action overhead to the paper's Random times
  bool paper = false;                    // show the paper's Table I figures beside the rows
  std::optional<Shard> shard;            // run only this slice of the scenes
  std::optional<std::string> db_file;    // also write every episode into this run database
  // --merge: no run; the shards' JSON outputs read and combined into the one table.
  std::vector<std::string> merge_inputs;
  bool partial = false;  // merge what is there even if shards are missing
  std::optional<std::string> json_file;
  std::optional<std::string> csv_file;
  bool progress = true;
  bool help = false;
  bool version = false;
};

struct EvalParse {
  EvalOptions options;
  std::string error;  // empty when the arguments are valid
};

EvalParse parseEvalOptions(const std::vector<std::string>& args);
std::string evalHelpText();

}  // namespace busboy
