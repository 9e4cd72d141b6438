#include "eval/batch_log.h"

#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "run_log.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using Json = nlohmann::json;

std::string cellOf(const Json& config) {
  if (config.value("devices", "") != "twin") return "batch simulator";
  return config.value("perception", "") == "on" ? "twin, perceiving" : "twin";
}

RunStart startOf(const Json& config, const EpisodeReport& e, const TableState& scene) {
  RunStart start;
  start.policy = e.policy;
  start.parameters = {
      {"bin_delay_s", e.bin_delay_s},
      {"drop_penalty_s", config.value("drop_penalty_s", Json())},
      {"scene_optimum", e.optimal_time_s ? Json{{"time_s", *e.optimal_time_s},
                                                {"trips", e.optimal_trips.value_or(0.0)}}
                                         : Json(nullptr)}};
  start.mode = RunMode::Auto;
  start.seed = e.seed;
  start.scene = scene;
  start.cell = cellOf(config);
  start.simulated = true;
  start.source = RunSource::Batch;
  start.scene_index = e.scene;
  const bool of_a_file = config.value("scene_file", Json()).is_string();
  if (const std::optional<Tier> tier = of_a_file ? std::nullopt : parseTier(e.tier)) {
    start.tier = static_cast<int>(*tier);
    start.table_label = "Tier " + e.tier + ", scene " + std::to_string(e.scene);
  } else {
    start.table_label = e.tier + ", run " + std::to_string(e.scene);
  }
  start.batch = config;
  return start;
}

void logEpisode(RunLog& log, const Json& config, const EpisodeReport& e, const TableState& scene) {
  const std::int64_t id = log.beginRun(startOf(config, e, scene));
  double started_s = 0.0;  // each action starts when the ones before it have taken their time
  for (const ActionRecord& record : e.metrics.records) {
    log.recordAction(id, record, std::nullopt, std::nullopt, started_s);
    started_s += record.measured_s;
  }
  log.endRun(id, RunState::Done, e.metrics);
}

EpisodeReport episodeOf(const LoggedRun& r, const TableLayout& layout, const std::string& file) {
  const std::string where = file + ": run " + std::to_string(r.id);
  const Json& delay = r.parameters.is_object() ? r.parameters.value("bin_delay_s", Json()) : Json();
  if (!delay.is_number() || !r.scene_index) {
    throw std::runtime_error(where + ": no bin delay or scene index (not busboy-eval's)");
  }
  EpisodeReport e;
  e.bin_delay_s = delay.get<double>();
  if (r.tier) {
    if (*r.tier < 0 || *r.tier > static_cast<int>(Tier::Banquet)) {
      throw std::runtime_error(where + ": tier " + std::to_string(*r.tier) + " is none");
    }
    e.tier = std::string(toString(static_cast<Tier>(*r.tier)));
  } else {
    e.tier = layout.tiers.front();  // the scene file's
  }
  e.scene = *r.scene_index;
  e.policy = r.policy;
  e.seed = r.seed;
  RunMetrics& m = e.metrics;
  m.policy = r.policy;
  m.seed = r.seed;
  m.actions = r.actions;
  m.trips = r.trips;
  m.binned = r.binned;
  m.dropped = r.dropped;
  m.left_on_table = r.left_on_table;
  m.failures = r.failures;
  // Every item ends in the bin, off the table or on it.
  m.items = r.binned + r.dropped + r.left_on_table;
  m.cleared = r.cleared;
  m.time_s = r.time_s;
  m.elapsed_s = r.elapsed_s;
  m.opt = r.opt;
  const Json& optimum = r.parameters.value("scene_optimum", Json());
  if (optimum.is_object()) {
    e.optimal_time_s = optimum.value("time_s", 0.0);
    e.optimal_trips = optimum.value("trips", 0.0);
  }
  return e;
}

}  // namespace

void logEpisodes(const std::filesystem::path& path, const Json& config,
                 const std::vector<EpisodeReport>& episodes, const SceneOfEpisode& scene_of) {
  RunLog log(path);
  RunLog::Transaction transaction(log);
  for (const std::size_t i : logOrder(layoutOfConfig(config), episodes)) {
    logEpisode(log, config, episodes[i], scene_of(episodes[i]));
  }
  transaction.commit();
}

void logMerged(const std::filesystem::path& path, const MergedEvaluation& merged,
               const SceneOfEpisode& scene_of) {
  RunLog log(path);
  // SQLite attaches no database inside a transaction: every shard database first.
  std::map<std::size_t, std::unique_ptr<AttachedRunDatabase>> shards;
  for (const EpisodeOrigin& origin : merged.origins) {
    if (!origin.run || shards.count(origin.input) > 0) continue;
    shards[origin.input] = std::make_unique<AttachedRunDatabase>(log, merged.files[origin.input]);
  }
  RunLog::Transaction transaction(log);
  for (const std::size_t i : logOrder(merged.layout, merged.episodes)) {
    const EpisodeOrigin& origin = merged.origins[i];
    if (origin.run) {
      shards.at(origin.input)->copyRun(*origin.run);
    } else {
      logEpisode(log, merged.configs[origin.input], merged.episodes[i],
                 scene_of(merged.episodes[i]));
    }
  }
  transaction.commit();
}

bool isRunDatabase(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char header[16] = {};
  return in.read(header, sizeof header) &&
         std::string(header, sizeof header) == std::string("SQLite format 3\0", 16);
}

std::optional<ShardInput> readShardDatabase(const std::string& file) {
  // A reader's connection: a shard's file is read, no run in it is marked or changed.
  const RunDatabase db(file);
  ShardInput input;
  input.file = file;
  std::optional<TableLayout> layout;
  const std::vector<LoggedRun> runs = readRuns(db);  // newest first
  for (auto r = runs.rbegin(); r != runs.rend(); ++r) {
    if (r->source != "batch") continue;
    if (!layout) {
      input.config = r->batch;
      try {
        layout = layoutOfConfig(input.config);
      } catch (const std::exception& e) {
        throw std::runtime_error(file + ": run " + std::to_string(r->id) + ": batch: " + e.what());
      }
    } else if (r->batch != input.config) {
      throw std::runtime_error(
          file + ": holds the batch runs of more than one evaluation (run " +
          std::to_string(r->id) +
          "'s differs from the first's); --merge takes one evaluation's shard per file");
    }
    if (r->status != "done") {
      throw std::runtime_error(file + ": run " + std::to_string(r->id) + " is " + r->status +
                               ", not done");
    }
    input.episodes.push_back(episodeOf(*r, *layout, file));
    input.runs.push_back(r->id);
  }
  if (!layout) return std::nullopt;
  return input;
}

}  // namespace busboy
