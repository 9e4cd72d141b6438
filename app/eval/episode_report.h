// One episode as busboy-eval reports it: in --json's "episodes" and as a batch run of the run
// database. Its scene is named by tier and index as in the whole run, never by its place in a
// shard, so that the episodes of shards line up with the unsharded run's and the table can be
// summed again from them (summariseEpisodes, sim/evaluation.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/table_state.h"
#include "run/run_metrics.h"
#include "sim/evaluation.h"

namespace busboy {

struct EpisodeReport;
// The scene an episode ran on (the run database keeps it with the run).
using SceneOfEpisode = std::function<TableState(const EpisodeReport&)>;

struct EpisodeReport {
  double bin_delay_s = 0.0;  // the table it belongs to (0 under the simple time model)
  std::string tier;          // its scene set's label: the tier's name, or the scene file's stem
  int scene = 0;             // the scene's index in its tier (or the run's of a scene file)
  std::string policy;
  std::uint64_t seed = 0;  // the scene's episode seed
  RunMetrics metrics;      // action records only when kept (--db)
  // The scene's optimum, when computed (the same on every policy's episode of the scene).
  std::optional<double> optimal_time_s;
  std::optional<double> optimal_trips;
};

// The deterministic figures: what the table is summed from, and what --db writes besides the
// actions. Wall-clock time (elapsed_s) is left out, so that the same episodes give the same JSON.
nlohmann::json episodeJson(const EpisodeReport& episode);
// Throws std::runtime_error naming `where` ("a.json: episodes[3]") and the field at fault.
EpisodeReport episodeFromJson(const nlohmann::json& json, const std::string& where);

// The shape of an evaluation's tables: a table per bin delay, a block per tier, a row per policy.
struct TableLayout {
  std::vector<double> bin_delays_s;
  std::vector<std::string> tiers;
  std::vector<std::string> policies;
};
// Read from rows (which are bin delay by tier by policy).
TableLayout layoutOf(const std::vector<EvaluationRow>& rows);
// What an evaluation's configuration (as --json writes it) lays out: its bin delays (only 0
// under the simple time model, which has none), its tiers (or the scene file's stem), its
// policies. Throws std::runtime_error naming the field ("config.tiers").
TableLayout layoutOfConfig(const nlohmann::json& config);

// The rows of `episodes` in `layout`, summed in (tier, scene, policy) order whatever order the
// episodes come in: the rows of the unsharded run, to the bit, from the union of its shards.
// Throws std::runtime_error for an episode outside the layout.
std::vector<EvaluationRow> rowsOf(const TableLayout& layout,
                                  const std::vector<EpisodeReport>& episodes);

// The order episodes are written into the run database in, as indices into `episodes`: bin
// delay, tier and policy as laid out, then the scene's index.
std::vector<std::size_t> logOrder(const TableLayout& layout,
                                  const std::vector<EpisodeReport>& episodes);

}  // namespace busboy
