// busboy-eval --merge: the shards of one evaluation made whole again, from their --json files or
// their run databases. The table is summed again from the episodes, in the unsharded run's
// order, so it is that run's to the bit. Inputs that do not fit together are refused with the
// file named: configurations that differ in anything but the shard (and the thread count),
// shards of different counts, a shard given twice, a shard missing (unless partial), an episode
// outside its file's shard or given twice, an episode of a shard missing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/episode_report.h"
#include "eval/eval_options.h"
#include "sim/evaluation.h"

namespace busboy {

// One input of a merge, as read from its file.
struct ShardInput {
  std::string file;
  nlohmann::json config;  // the evaluation's, as --json writes it (a database's batch runs hold it)
  std::vector<EpisodeReport> episodes;
  std::vector<std::int64_t> runs;  // a database's: each episode's run id in it; empty for JSON
};

// Where a merged episode came from.
struct EpisodeOrigin {
  std::size_t input = 0;            // the index of its ShardInput
  std::optional<std::int64_t> run;  // its run in that input's database
};

struct MergedEvaluation {
  // The shards' configuration with "shard" null (as the unsharded run's), and "merged_from":
  // [{"file", "shard": "K/N"}], and with partial, "missing_shards": [K, ...].
  nlohmann::json config;
  TableLayout layout;
  std::vector<EvaluationRow> rows;
  std::vector<EpisodeReport> episodes;  // in the order the unsharded run lists them
  std::vector<EpisodeOrigin> origins;   // one per episode
  // Each input's file and configuration, as EpisodeOrigin::input counts them.
  std::vector<std::string> files;
  std::vector<nlohmann::json> configs;
  int shard_count = 1;              // N of the inputs' K/N
  std::vector<int> missing_shards;  // with partial
};

// The shard a configuration says it is: config.shard, or 1/1 when null. Throws naming `file`.
Shard shardOfConfig(const nlohmann::json& config, const std::string& file);

// A --json document. Throws std::runtime_error naming the file.
ShardInput shardInputOfJson(const std::string& file, const nlohmann::json& document);
ShardInput readShardJson(const std::string& file);

// Throws std::runtime_error naming the file at fault.
MergedEvaluation mergeShards(std::vector<ShardInput> inputs, bool partial);

}  // namespace busboy
