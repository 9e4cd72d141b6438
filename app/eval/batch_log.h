// busboy-eval's episodes as batch runs of the run database (runlog/run_log.h), beside the
// console's live runs: each episode a run with its scene, seed, the evaluation's configuration
// ("batch"), its actions when they were kept, and its figures. A run's parameters hold what the
// table needs beyond the run's figures: {"bin_delay_s", "drop_penalty_s", "scene_optimum":
// {"time_s", "trips"} or null}, so that shard databases can be merged into the one table.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/episode_report.h"
#include "eval/shard_merge.h"

namespace busboy {

// Writes `episodes` into the database at `path` (created if missing) in one commit, in the log's
// order (logOrder: bin delay, tier, policy, scene), so the file is the same whatever the threads.
// Throws RunLogError naming the file.
void logEpisodes(const std::filesystem::path& path, const nlohmann::json& config,
                 const std::vector<EpisodeReport>& episodes, const SceneOfEpisode& scene_of);

// A merge's runs into `path`, in the log's order: each run that came from a shard database
// copied from it with its actions as they were logged, each episode from a --json file written
// from its figures (JSON keeps no actions).
void logMerged(const std::filesystem::path& path, const MergedEvaluation& merged,
               const SceneOfEpisode& scene_of);

// Whether `file` starts as an SQLite database does (else --merge reads it as JSON).
bool isRunDatabase(const std::string& file);
// The batch runs of a shard's database as a merge input; none when it holds no batch runs (the
// database of a shard that held no scenes). Refused, naming the file, when it holds the runs of
// more than one evaluation or a run not done.
std::optional<ShardInput> readShardDatabase(const std::string& file);

}  // namespace busboy
