#include "sim/evaluation.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "common/check.h"
#include "common/rng.h"
#include "planning/clearing_planner.h"
#include "sim/simulated_cell.h"
#include "sim/time_model_cost.h"

namespace busboy {

std::uint64_t tierSceneSeed(Tier tier, std::uint64_t seed, int index) {
  return mixSeed(mixSeed(seed, toString(tier)), static_cast<std::uint64_t>(index));
}

std::uint64_t repeatedSceneSeed(std::uint64_t seed, int index) {
  return mixSeed(seed, static_cast<std::uint64_t>(index));
}

SceneSet generateTierScenes(Tier tier, int count, std::uint64_t seed, const CellParameters& cell) {
  SceneSet set;
  set.label = std::string(toString(tier));
  for (int i = 0; i < count; ++i) {
    const std::uint64_t scene_seed = tierSceneSeed(tier, seed, i);
    set.scenes.push_back(generateScene(tier, scene_seed, cell));
    set.seeds.push_back(scene_seed);
  }
  return set;
}

SceneSet repeatedScene(std::string label, const TableState& scene, int count, std::uint64_t seed) {
  SceneSet set;
  set.label = std::move(label);
  for (int i = 0; i < count; ++i) {
    set.scenes.push_back(scene);
    set.seeds.push_back(repeatedSceneSeed(seed, i));
  }
  return set;
}

Evaluation evaluateEpisodes(const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
                            const PlanningModel& model, const TimeModel& time_model,
                            const std::function<void(const EvaluationProgress&)>& progress) {
  const TimeModelCost cost(time_model, model, settings.noise);
  EvaluationSettings with_cost = settings;
  if (!with_cost.cost) with_cost.cost = &cost;
  const bool record_world = settings.episode.record_actions && settings.keep_record_states;
  const CellFactory cells = [&](const TableState& scene, std::uint64_t seed,
                                const OutcomeSimulator& simulator) {
    SimulatedCellOptions options;
    options.time_model = &time_model;
    options.record_world = record_world;
    return std::make_unique<SimulatedCell>(scene, simulator, seed, std::move(options));
  };
  return evaluateEpisodes(sets, with_cost, model, cells, progress);
}

std::vector<EvaluationRow> evaluate(
    const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
    const PlanningModel& model, const TimeModel& time_model,
    const std::function<void(const EvaluationProgress&)>& progress) {
  return evaluateEpisodes(sets, settings, model, time_model, progress).rows;
}

std::vector<EvaluationRow> evaluate(
    const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
    const PlanningModel& model, const CellFactory& cells,
    const std::function<void(const EvaluationProgress&)>& progress) {
  return evaluateEpisodes(sets, settings, model, cells, progress).rows;
}

CellFactory deviceCells(std::shared_ptr<const CellMotion> motion,
                        const KinematicTimeModel::Parameters& overheads) {
  return [motion = std::move(motion), overheads](
             const TableState& scene, std::uint64_t seed,
             const OutcomeSimulator& simulator) -> std::unique_ptr<Cell> {
    SimulatedCellOptions options;
    options.motion = motion;
    options.overheads = overheads;
    options.record_world = false;
    return std::make_unique<SimulatedCell>(scene, simulator, seed, std::move(options));
  };
}

Evaluation evaluateEpisodes(const std::vector<SceneSet>& sets, const EvaluationSettings& settings,
                            const PlanningModel& model, const CellFactory& cells,
                            const std::function<void(const EvaluationProgress&)>& progress) {
  std::vector<std::unique_ptr<Policy>> policies;
  for (const std::string& name : settings.policies)
    policies.push_back(makePolicy(name, model, settings.cost));
  const OutcomeSimulator simulator(model, settings.noise);

  struct Task {
    std::size_t set;
    std::size_t scene;
    std::size_t policy;
  };
  std::vector<Task> tasks;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    BUSBOY_CHECK(sets[s].scenes.size() == sets[s].seeds.size(),
                 "a scene set needs one seed per scene");
    for (std::size_t i = 0; i < sets[s].scenes.size(); ++i) {
      for (std::size_t p = 0; p < policies.size(); ++p) tasks.push_back({s, i, p});
    }
  }
  std::vector<RunMetrics> results(tasks.size());
  std::vector<std::optional<Optimum>> optima(tasks.size());  // on each scene's first task
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      try {
        const Task& task = tasks[t];
        const std::uint64_t seed = sets[task.set].seeds[task.scene];
        const std::unique_ptr<Cell> cell =
            cells(sets[task.set].scenes[task.scene], seed, simulator);
        results[t] = runEpisode(*cell, *policies[task.policy], model, seed, settings.episode);
        if (!settings.keep_record_states) {
          for (ActionRecord& r : results[t].records) {
            r.observed = TableState(r.observed.table());
            r.effects.world_after.reset();
            r.decision.plan.reset();
          }
        }
        if (settings.optimum && settings.cost && task.policy == 0) {
          optima[t] = findOptimum(sets[task.set].scenes[task.scene], model, *settings.cost);
        }
      } catch (...) {
        const std::lock_guard lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        next = tasks.size();
        return;
      }
      const std::lock_guard lock(progress_mutex);
      ++done;
      if (progress) progress(EvaluationProgress{done, tasks.size()});
    }
  };
  const int thread_count =
      std::clamp(settings.threads, 1, std::max(1, static_cast<int>(tasks.size())));
  {
    std::vector<std::jthread> threads;
    for (int i = 1; i < thread_count; ++i) threads.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);

  Evaluation evaluation;
  evaluation.episodes.reserve(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    // Tasks run policy after policy on each scene, and the optimum sits on the scene's first.
    const std::optional<Optimum>& optimum = optima[t - tasks[t].policy];
    EpisodeResult episode{tasks[t].set,          tasks[t].scene,
                          tasks[t].policy,       sets[tasks[t].set].seeds[tasks[t].scene],
                          std::move(results[t]), std::nullopt,
                          std::nullopt};
    if (optimum) {
      episode.optimal_time_s = optimum->fastest.expected_seconds;
      episode.optimal_trips = optimum->fewest_trips.trips;
    }
    evaluation.episodes.push_back(std::move(episode));
  }
  std::vector<std::string> labels;
  for (const SceneSet& set : sets) labels.push_back(set.label);
  evaluation.rows = summariseEpisodes(labels, settings.policies, evaluation.episodes);
  return evaluation;
}

std::vector<EvaluationRow> summariseEpisodes(const std::vector<std::string>& set_labels,
                                             const std::vector<std::string>& policies,
                                             const std::vector<EpisodeResult>& episodes) {
  std::vector<EvaluationRow> rows;
  for (std::size_t s = 0; s < set_labels.size(); ++s) {
    std::optional<std::size_t> random_row;
    const std::size_t first_row = rows.size();
    double optimal_time = 0.0;
    double optimal_trips = 0.0;
    int optima_found = 0;
    for (const EpisodeResult& e : episodes) {
      // One figure per scene: the first policy's episode carries it for the scene.
      if (e.set != s || e.policy != 0 || !e.optimal_time_s) continue;
      optimal_time += *e.optimal_time_s;
      optimal_trips += e.optimal_trips.value_or(0.0);
      ++optima_found;
    }
    for (std::size_t p = 0; p < policies.size(); ++p) {
      EvaluationRow row;
      row.tier = set_labels[s];
      row.policy = policies[p];
      for (const EpisodeResult& e : episodes) {
        if (e.set != s || e.policy != p) continue;
        const RunMetrics& r = e.metrics;
        ++row.scenes;
        row.time_s += r.time_s;
        row.opt += r.opt;
        row.failures += r.failures;
        row.cleared += r.cleared ? 1.0 : 0.0;
        row.trips += r.trips;
        row.actions += r.actions;
      }
      if (row.scenes > 0) {
        const double n = row.scenes;
        row.time_s /= n;
        row.opt /= n;
        row.cleared /= n;
        row.trips /= n;
        row.actions /= n;
      }
      if (optima_found > 0) {
        row.optimal_time_s = optimal_time / optima_found;
        row.optimal_trips = optimal_trips / optima_found;
        if (*row.optimal_time_s > 0.0) row.optimum_gap = row.time_s / *row.optimal_time_s - 1.0;
      }
      if (row.policy == "random") random_row = rows.size();
      rows.push_back(row);
    }
    if (random_row) {
      const EvaluationRow& base = rows[*random_row];
      for (std::size_t r = first_row; r < rows.size(); ++r) {
        if (rows[r].time_s > 0.0) rows[r].time_ratio = base.time_s / rows[r].time_s;
        if (base.opt > 0.0) rows[r].opt_ratio = rows[r].opt / base.opt;
      }
    }
  }
  return rows;
}

}  // namespace busboy
