// Batch evaluation: policies over sets of scenes, in parallel, summarised like the paper's
// Table I. Results do not depend on the number of threads: every episode's seed comes from its
// scene, and rows are assembled in a fixed order.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/table_state.h"
#include "planning/action_cost.h"
#include "planning/planning_model.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/kinematic_time_model.h"
#include "sim/noise_model.h"
#include "sim/time_model.h"

namespace busboy {

struct SceneSet {
  std::string label;  // the tier name, or the scene file's name
  std::vector<TableState> scenes;
  std::vector<std::uint64_t> seeds;  // one per scene: the episode seed of every policy on it
};

// The episode seed of scene `index` of a tier's set, and of run `index` of a repeated scene.
std::uint64_t tierSceneSeed(Tier tier, std::uint64_t seed, int index);
std::uint64_t repeatedSceneSeed(std::uint64_t seed, int index);

// `count` scenes of a tier; scene i is generated from, and runs with, tierSceneSeed(tier, seed, i).
SceneSet generateTierScenes(Tier tier, int count, std::uint64_t seed,
                            const CellParameters& cell = defaultCell());
// One scene run `count` times, each with its own episode seed.
SceneSet repeatedScene(std::string label, const TableState& scene, int count, std::uint64_t seed);

struct EvaluationSettings {
  std::vector<std::string> policies{"random", "pull", "stack"};
  NoiseModel noise{};
  int threads = 1;
  EpisodeOptions episode{.check_rules = true, .record_actions = false};
  // What the consolidate policy minimises and the optimum is computed with (must outlive the
  // call). The time-model overload of evaluate() fills it from its time model and the noise
  // when null; with none, consolidate minimises trips and no optimum is computed.
  const ActionCost* cost = nullptr;
  // Compute every scene's optimum (planning/clearing_planner.h) for the gap columns.
  bool optimum = true;
  // With episode.record_actions, evaluateEpisodes() keeps each episode's action records; their
  // table states and plans only with this (thousands of episodes' states do not fit in memory).
  bool keep_record_states = false;
};

struct EvaluationRow {
  std::string tier;
  double bin_delay_s =
      0.0;  // the time model's delay each way to the bin (a label, set by the caller)
  std::string policy;
  int scenes = 0;
  double time_s = 0.0;               // mean time to clear (or to stop) per scene, seconds
  double opt = 0.0;                  // mean objects per trip
  int failures = 0;                  // total items that did not reach the bin
  std::optional<double> time_ratio;  // Random's mean time / this policy's (when Random ran)
  std::optional<double> opt_ratio;   // this policy's mean OpT / Random's
  double cleared = 0.0;              // fraction of scenes cleared completely
  double trips = 0.0;                // mean trips to the bin
  double actions = 0.0;              // mean actions
  // The scenes' optimum under the same rules and cost (exact up to the planner's exact stack
  // limit, else the anytime planner's best): mean least expected time (s), mean fewest trips,
  // and this policy's mean time relative to it (time_s / optimal_time_s - 1).
  std::optional<double> optimal_time_s;
  std::optional<double> optimal_trips;
  std::optional<double> optimum_gap;
};

// One episode of an evaluation: a policy on one scene of a set.
struct EpisodeResult {
  std::size_t set = 0;     // the scene set's index
  std::size_t scene = 0;   // the scene's index within its set
  std::size_t policy = 0;  // the index into EvaluationSettings::policies
  std::uint64_t seed = 0;  // the scene's episode seed
  RunMetrics metrics;
  // The scene's optimum (the same on every policy's episode of the scene), when computed.
  std::optional<double> optimal_time_s;  // least expected time, s
  std::optional<double> optimal_trips;   // fewest trips
};

struct Evaluation {
  std::vector<EvaluationRow> rows;
  std::vector<EpisodeResult> episodes;  // in (set, scene, policy) order
};

// The rows of episodes given in (set, scene, policy) order; set s is labelled set_labels[s].
// Means are summed in that order, so the rows of the same episodes are the same to the bit,
// however they were run (threads, or shards of the scenes merged afterwards).
std::vector<EvaluationRow> summariseEpisodes(const std::vector<std::string>& set_labels,
                                             const std::vector<std::string>& policies,
                                             const std::vector<EpisodeResult>& episodes);

struct EvaluationProgress {
  std::size_t done = 0;
  std::size_t total = 0;
};

// Makes the cell of one episode, on `scene` with the episode's seed (called from the worker
// threads; each episode gets its own cell, which holds the world and the devices).
using CellFactory = std::function<std::unique_ptr<Cell>(const TableState& scene, std::uint64_t seed,
                                                        const OutcomeSimulator& simulator)>;

// Cells whose actions the simulated arm and gripper execute, seeing the truth; each action takes
// what the devices' clock says plus `overheads` (sensing, planning, bin delays).
CellFactory deviceCells(std::shared_ptr<const CellMotion> motion,
                        const KinematicTimeModel::Parameters& overheads);

// Every episode a clearing run (run/clearing_run.h) in Auto mode on a cell of `cells`.
std::vector<EvaluationRow> evaluate(
    const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
    const PlanningModel& model, const CellFactory& cells,
    const std::function<void(const EvaluationProgress&)>& progress = {});

// The same on the simulated cell that sees the truth and times actions with `time_model`.
// Rows in scene-set order, policies in the order given. `progress` is called from worker
// threads, serialised, after each episode.
std::vector<EvaluationRow> evaluate(
    const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
    const PlanningModel& model, const TimeModel& time_model,
    const std::function<void(const EvaluationProgress&)>& progress = {});

// evaluate(), keeping every episode besides the rows.
Evaluation evaluateEpisodes(const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
                            const PlanningModel& model, const CellFactory& cells,
                            const std::function<void(const EvaluationProgress&)>& progress = {});
Evaluation evaluateEpisodes(const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
                            const PlanningModel& model, const TimeModel& time_model,
                            const std::function<void(const EvaluationProgress&)>& progress = {});

}  // namespace busboy
