#include "eval/shard_merge.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/format.h"

namespace busboy {
namespace {

using Json = nlohmann::json;

// What may differ between shards of one evaluation: which shard, and how many threads ran it.
bool shardOnly(const std::string& key) { return key == "shard" || key == "threads"; }

std::string shardName(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

// The first key, other than the shard's own, whose value differs; "" when none does.
std::string differingKey(const Json& a, const Json& b) {
  std::set<std::string> keys;
  for (const auto& [k, v] : a.items()) keys.insert(k);
  for (const auto& [k, v] : b.items()) keys.insert(k);
  for (const std::string& k : keys) {
    if (!shardOnly(k) && a.value(k, Json()) != b.value(k, Json())) return k;
  }
  return {};
}

template <typename T>
std::ptrdiff_t place(const std::vector<T>& values, const T& value) {
  const auto found = std::find(values.begin(), values.end(), value);
  return found == values.end() ? -1 : found - values.begin();
}

std::string episodeName(const EpisodeReport& e) {
  return "scene " + std::to_string(e.scene) + " of '" + e.tier + "' with " + e.policy +
         " (bin delay " + formatFixed(e.bin_delay_s, 1) + " s)";
}

// How many of `scenes` scenes `shard` holds: those i < scenes with i mod N == K - 1.
int scenesHeld(const Shard& shard, int scenes) {
  return std::max(0, (scenes - shard.index + shard.count) / shard.count);
}

// Every episode of `input` fits the layout and its shard; every one the shard holds is there.
void checkEpisodes(const ShardInput& input, const Shard& shard, const TableLayout& layout,
                   int scenes) {
  using Key = std::tuple<std::ptrdiff_t, std::ptrdiff_t, int,
                         std::ptrdiff_t>;  // bin delay, tier, scene, policy
  std::set<Key> seen;
  for (const EpisodeReport& e : input.episodes) {
    const Key key{place(layout.bin_delays_s, e.bin_delay_s), place(layout.tiers, e.tier), e.scene,
                  place(layout.policies, e.policy)};
    if (std::get<0>(key) < 0 || std::get<1>(key) < 0 || std::get<3>(key) < 0 || e.scene >= scenes) {
      throw std::runtime_error(input.file + ": " + episodeName(e) +
                               " is no episode of its configuration");
    }
    if (!shard.holds(e.scene)) {
      throw std::runtime_error(input.file + ": " + episodeName(e) + " is not in shard " +
                               shardName(shard));
    }
    if (!seen.insert(key).second)
      throw std::runtime_error(input.file + ": " + episodeName(e) + " is there twice");
  }
  const std::size_t held = static_cast<std::size_t>(scenesHeld(shard, scenes));
  const std::size_t expected =
      held * layout.bin_delays_s.size() * layout.tiers.size() * layout.policies.size();
  if (seen.size() != expected) {
    throw std::runtime_error(input.file + ": " + std::to_string(seen.size()) +
                             " episodes, but shard " + shardName(shard) +
                             " of its configuration has " + std::to_string(expected));
  }
}

}  // namespace

Shard shardOfConfig(const Json& config, const std::string& file) {
  const Json& s = config.value("shard", Json());
  if (s.is_null()) return Shard{};  // the whole run: shard 1 of 1
  const Json& index = s.is_object() ? s.value("index", Json()) : Json();
  const Json& count = s.is_object() ? s.value("count", Json()) : Json();
  if (index.is_number_integer() && count.is_number_integer()) {
    const Shard shard{index.get<int>(), count.get<int>()};
    if (shard.index >= 1 && shard.index <= shard.count) return shard;
  }
  throw std::runtime_error(
      file + ": config.shard: expected {\"index\": K, \"count\": N} with 1 <= K <= N, got " +
      s.dump());
}

ShardInput shardInputOfJson(const std::string& file, const Json& document) {
  if (!document.is_object() || !document.contains("config") || !document["config"].is_object()) {
    throw std::runtime_error(file +
                             ": expected what busboy-eval --json writes: an object with 'config'");
  }
  const auto episodes = document.find("episodes");
  if (episodes == document.end()) {
    throw std::runtime_error(
        file + ": no 'episodes' (written by a busboy-eval from before --merge? run it again)");
  }
  if (!episodes->is_array()) throw std::runtime_error(file + ": episodes: expected a list");
  ShardInput input;
  input.file = file;
  input.config = document["config"];
  for (std::size_t i = 0; i < episodes->size(); ++i) {
    input.episodes.push_back(
        episodeFromJson((*episodes)[i], file + ": episodes[" + std::to_string(i) + "]"));
  }
  return input;
}

ShardInput readShardJson(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  const Json document = Json::parse(text.str(), nullptr, false);
  if (document.is_discarded())
    throw std::runtime_error(file + ": not JSON (expected what busboy-eval --json writes)");
  return shardInputOfJson(file, document);
}

MergedEvaluation mergeShards(std::vector<ShardInput> inputs, bool partial) {
  if (inputs.empty()) throw std::runtime_error("nothing to merge");
  const ShardInput& first = inputs.front();
  MergedEvaluation merged;
  try {
    merged.layout = layoutOfConfig(first.config);
  } catch (const std::exception& e) {
    throw std::runtime_error(first.file + ": " + e.what());
  }
  const Json& scenes_json = first.config.value("scenes", Json());
  if (!scenes_json.is_number_integer())
    throw std::runtime_error(first.file + ": config.scenes: expected a whole number");
  const int scenes = scenes_json.get<int>();
  const Shard first_shard = shardOfConfig(first.config, first.file);
  std::map<int, std::string> files_by_shard;
  for (const ShardInput& in : inputs) {
    if (const std::string key = differingKey(first.config, in.config); !key.empty()) {
      throw std::runtime_error(in.file + ": not a shard of the evaluation " + first.file +
                               " is one of: '" + key + "' is " +
                               in.config.value(key, Json()).dump() + " there and " +
                               first.config.value(key, Json()).dump() + " in " + first.file);
    }
    const Shard shard = shardOfConfig(in.config, in.file);
    if (shard.count != first_shard.count) {
      throw std::runtime_error(in.file + " is shard " + shardName(shard) + ", but " + first.file +
                               " is shard " + shardName(first_shard) +
                               ": shards of different counts");
    }
    const auto [at, added] = files_by_shard.emplace(shard.index, in.file);
    if (!added)
      throw std::runtime_error(in.file + " and " + at->second + " are both shard " +
                               shardName(shard));
    checkEpisodes(in, shard, merged.layout, scenes);
  }
  merged.shard_count = first_shard.count;
  std::string given;
  for (const auto& [index, file] : files_by_shard)
    given += (given.empty() ? "" : ", ") + std::to_string(index);
  for (int k = 1; k <= first_shard.count; ++k) {
    // A shard of no scenes (more shards than scenes) has nothing to miss.
    if (files_by_shard.count(k) == 0 && scenesHeld(Shard{k, first_shard.count}, scenes) > 0) {
      merged.missing_shards.push_back(k);
    }
  }
  if (!merged.missing_shards.empty() && !partial) {
    throw std::runtime_error(
        "shard " + std::to_string(merged.missing_shards.front()) + "/" +
        std::to_string(first_shard.count) + " is missing (the files are shards " + given + " of " +
        std::to_string(first_shard.count) + "); add its file, or --partial to merge without it");
  }
  merged.config = first.config;
  merged.config["shard"] = nullptr;
  Json& sources = merged.config["merged_from"] = Json::array();
  for (const ShardInput& in : inputs) {
    merged.files.push_back(in.file);
    merged.configs.push_back(in.config);
    sources.push_back({{"file", in.file}, {"shard", shardName(shardOfConfig(in.config, in.file))}});
  }
  if (!merged.missing_shards.empty()) merged.config["missing_shards"] = merged.missing_shards;
  // The unsharded run's order: bin delay, tier, scene, policy.
  const TableLayout& layout = merged.layout;
  const auto key = [&](const EpisodeReport& e) {
    return std::make_tuple(place(layout.bin_delays_s, e.bin_delay_s), place(layout.tiers, e.tier),
                           e.scene, place(layout.policies, e.policy));
  };
  std::vector<std::pair<EpisodeReport, EpisodeOrigin>> all;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t e = 0; e < inputs[i].episodes.size(); ++e) {
      const std::optional<std::int64_t> run =
          inputs[i].runs.empty() ? std::nullopt : std::optional(inputs[i].runs[e]);
      all.emplace_back(std::move(inputs[i].episodes[e]), EpisodeOrigin{i, run});
    }
  }
  std::sort(all.begin(), all.end(),
            [&](const auto& a, const auto& b) { return key(a.first) < key(b.first); });
  for (auto& [episode, origin] : all) {
    merged.episodes.push_back(std::move(episode));
    merged.origins.push_back(origin);
  }
  merged.rows = rowsOf(layout, merged.episodes);
  return merged;
}

}  // namespace busboy
