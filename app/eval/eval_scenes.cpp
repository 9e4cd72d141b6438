#include "eval/eval_scenes.h"

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "common/log.h"
#include "model/scene_file.h"

namespace busboy {

EvalScenes evalScenes(const EvalOptions& o, const CellParameters& cell) {
  const Shard shard = o.shard.value_or(Shard{});
  EvalScenes out;
  const auto add = [&](SceneSet set, std::optional<Tier> tier, auto&& sceneAndSeed) {
    std::vector<int> indices;
    for (int i = 0; i < o.scenes; ++i) {
      if (!shard.holds(i)) continue;
      auto [scene, seed] = sceneAndSeed(i);
      set.scenes.push_back(std::move(scene));
      set.seeds.push_back(seed);
      indices.push_back(i);
    }
    out.sets.push_back(std::move(set));
    out.indices.push_back(std::move(indices));
    out.tiers.push_back(tier);
  };
  if (o.scene_file) {
    SceneDocument doc = loadScene(*o.scene_file, cell);
    for (const std::string& w : doc.warnings) log(LogLevel::Warning, *o.scene_file + ": " + w);
    SceneSet set;
    set.label = std::filesystem::path(*o.scene_file).stem().string();
    add(std::move(set), std::nullopt,
        [&](int i) { return std::make_pair(doc.state, repeatedSceneSeed(o.seed, i)); });
    return out;
  }
  for (const Tier t : o.tiers) {
    // As generateTierScenes makes them: scene i generated from, and run with, its seed.
    SceneSet set;
    set.label = std::string(toString(t));
    add(std::move(set), t, [&](int i) {
      const std::uint64_t seed = tierSceneSeed(t, o.seed, i);
      return std::make_pair(generateScene(t, seed, cell), seed);
    });
  }
  return out;
}

SceneOfEpisode scenesOf(const EvalScenes& scenes) {
  std::map<std::pair<std::string, int>, const TableState*> by_episode;
  for (std::size_t s = 0; s < scenes.sets.size(); ++s) {
    for (std::size_t i = 0; i < scenes.sets[s].scenes.size(); ++i) {
      by_episode[{scenes.sets[s].label, scenes.indices[s][i]}] = &scenes.sets[s].scenes[i];
    }
  }
  return [by_episode = std::move(by_episode)](const EpisodeReport& e) {
    return *by_episode.at({e.tier, e.scene});
  };
}

SceneOfEpisode scenesOfConfig(const nlohmann::json& config, const CellParameters& cell) {
  const nlohmann::json& file = config.value("scene_file", nlohmann::json());
  if (file.is_string()) {
    // Loaded when first asked for: a merge that copies every run from databases needs it not.
    auto loaded = std::make_shared<std::optional<TableState>>();
    return [loaded, path = file.get<std::string>(), cell](const EpisodeReport&) {
      if (!*loaded) *loaded = loadScene(path, cell).state;
      return **loaded;
    };
  }
  return [cell](const EpisodeReport& e) {
    const std::optional<Tier> tier = parseTier(e.tier);
    if (!tier) throw std::runtime_error("an episode of tier '" + e.tier + "', which is none");
    return generateScene(*tier, e.seed, cell);  // a tier's scene is generated from its episode seed
  };
}

}  // namespace busboy
