// The scenes busboy-eval runs: every tier's generated scenes, or the runs of one scene file; of a
// shard, only its slice, each scene with the index and seed it has in the whole run.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/episode_report.h"
#include "eval/eval_options.h"
#include "model/cell_parameters.h"
#include "sim/evaluation.h"

namespace busboy {

struct EvalScenes {
  std::vector<SceneSet> sets;
  // Per set: each scene's index in the whole run (tierSceneSeed's index), and the tier it was
  // generated for (none for a scene file's runs).
  std::vector<std::vector<int>> indices;
  std::vector<std::optional<Tier>> tiers;
};

// Loads the scene file (its warnings go to the log) or generates the tiers' scenes.
EvalScenes evalScenes(const EvalOptions& options, const CellParameters& cell);

// The scenes of `scenes` by their episodes (tier and index in the whole run).
SceneOfEpisode scenesOf(const EvalScenes& scenes);
// The scenes of an evaluation's episodes made again from its configuration (as --json writes
// it): a tier's scene generated from the episode's seed, or the scene file loaded again (when
// first asked for; a file that is gone throws then, naming it).
SceneOfEpisode scenesOfConfig(const nlohmann::json& config, const CellParameters& cell);

}  // namespace busboy
