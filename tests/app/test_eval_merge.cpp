// busboy-eval's shards and merges, in memory: a shard's scenes keep their index and seed, the
// table summed again from episodes is the evaluation's to the bit, shards merge into the whole,
// and inputs that do not fit together are refused with the file named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "eval/episode_report.h"
#include "eval/eval_scenes.h"
#include "eval/shard_merge.h"
#include "scenario/tiers.h"
#include "sim/evaluation.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

// An evaluation of tiers 1 and 2 under the simple time model, its episodes as busboy-eval
// reports them (every scene index its own, as in an unsharded run).
struct SmallEvaluation {
  Evaluation evaluation;
  std::vector<EpisodeReport> reports;
  Json config;
};

const SmallEvaluation& smallEvaluation() {
  static const SmallEvaluation small = [] {
    SmallEvaluation s;
    const std::vector<SceneSet> sets{generateTierScenes(Tier::One, 4, 7),
                                     generateTierScenes(Tier::Two, 4, 7)};
    EvaluationSettings settings;
    settings.threads = 2;
    s.evaluation = evaluateEpisodes(sets, settings, defaultPlanningModel(), SimpleTimeModel{});
    for (const EpisodeResult& r : s.evaluation.episodes) {
      s.reports.push_back(EpisodeReport{0.0, sets[r.set].label, static_cast<int>(r.scene),
                                        settings.policies[r.policy], r.seed, r.metrics,
                                        r.optimal_time_s, r.optimal_trips});
    }
    s.config = {{"tiers", {"1", "2"}},
                {"scene_file", nullptr},
                {"policies", settings.policies},
                {"scenes", 4},
                {"seed", 7},
                {"threads", 2},
                {"time_model", "simple"},
                {"bin_delays_s", {0.0}},
                {"shard", nullptr}};
    return s;
  }();
  return small;
}

void expectSameRows(const std::vector<EvaluationRow>& a, const std::vector<EvaluationRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].tier, b[i].tier) << i;
    EXPECT_EQ(a[i].policy, b[i].policy) << i;
    EXPECT_EQ(a[i].scenes, b[i].scenes) << i;
    // Exactly: the same episodes summed in the same order.
    EXPECT_EQ(a[i].time_s, b[i].time_s) << i;
    EXPECT_EQ(a[i].opt, b[i].opt) << i;
    EXPECT_EQ(a[i].failures, b[i].failures) << i;
    EXPECT_EQ(a[i].cleared, b[i].cleared) << i;
    EXPECT_EQ(a[i].trips, b[i].trips) << i;
    EXPECT_EQ(a[i].actions, b[i].actions) << i;
    EXPECT_EQ(a[i].time_ratio, b[i].time_ratio) << i;
    EXPECT_EQ(a[i].opt_ratio, b[i].opt_ratio) << i;
    EXPECT_EQ(a[i].optimal_time_s, b[i].optimal_time_s) << i;
    EXPECT_EQ(a[i].optimal_trips, b[i].optimal_trips) << i;
    EXPECT_EQ(a[i].optimum_gap, b[i].optimum_gap) << i;
  }
}

// Shard K of N of the small evaluation as a --json document.
Json shardDocument(int k, int n) {
  const SmallEvaluation& s = smallEvaluation();
  Json document;
  document["config"] = s.config;
  document["config"]["shard"] = n == 1 ? Json(nullptr) : Json{{"index", k}, {"count", n}};
  document["episodes"] = Json::array();
  for (const EpisodeReport& e : s.reports) {
    if (Shard{k, n}.holds(e.scene)) document["episodes"].push_back(episodeJson(e));
  }
  return document;
}

std::vector<ShardInput> shards(int n) {
  std::vector<ShardInput> inputs;
  for (int k = 1; k <= n; ++k)
    inputs.push_back(shardInputOfJson("shard-" + std::to_string(k) + ".json", shardDocument(k, n)));
  return inputs;
}

template <typename Call>
std::string errorOf(Call call) {
  try {
    call();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string mergeError(std::vector<ShardInput> inputs, bool partial = false) {
  return errorOf([&] { mergeShards(std::move(inputs), partial); });
}

TEST(EvalEpisodes, JsonKeepsEveryFigure) {
  const EpisodeReport& e = smallEvaluation().reports.at(5);
  const EpisodeReport back = episodeFromJson(episodeJson(e), "here");
  EXPECT_EQ(back.tier, e.tier);
  EXPECT_EQ(back.scene, e.scene);
  EXPECT_EQ(back.policy, e.policy);
  EXPECT_EQ(back.seed, e.seed);
  EXPECT_EQ(back.metrics.items, e.metrics.items);
  EXPECT_EQ(back.metrics.actions, e.metrics.actions);
  EXPECT_EQ(back.metrics.trips, e.metrics.trips);
  EXPECT_EQ(back.metrics.binned, e.metrics.binned);
  EXPECT_EQ(back.metrics.failures, e.metrics.failures);
  EXPECT_EQ(back.metrics.cleared, e.metrics.cleared);
  EXPECT_EQ(back.metrics.time_s, e.metrics.time_s);  // to the bit through the text
  EXPECT_EQ(back.metrics.opt, e.metrics.opt);
  EXPECT_EQ(back.optimal_time_s, e.optimal_time_s);
  EXPECT_EQ(episodeJson(back), episodeJson(e));
}

TEST(EvalEpisodes, JsonNamesTheFieldAtFault) {
  Json j = episodeJson(smallEvaluation().reports.at(0));
  j.erase("time_s");
  EXPECT_EQ(errorOf([&] { episodeFromJson(j, "a.json: episodes[0]"); }),
            "a.json: episodes[0]: no 'time_s'");
  j = episodeJson(smallEvaluation().reports.at(0));
  j["seed"] = -4;
  EXPECT_EQ(errorOf([&] { episodeFromJson(j, "a.json: episodes[0]"); }),
            "a.json: episodes[0].seed: expected a non-negative whole number, got -4");
}

TEST(EvalEpisodes, RowsSummedAgainAreTheEvaluationsInAnyOrder) {
  const SmallEvaluation& s = smallEvaluation();
  const TableLayout layout = layoutOfConfig(s.config);
  EXPECT_EQ(layout.tiers, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(layout.bin_delays_s, (std::vector<double>{0.0}));
  expectSameRows(rowsOf(layout, s.reports), s.evaluation.rows);
  std::vector<EpisodeReport> shuffled = s.reports;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  expectSameRows(rowsOf(layout, shuffled), s.evaluation.rows);
}

TEST(EvalEpisodes, TheLogOrderIsTierPolicyScene) {
  const SmallEvaluation& s = smallEvaluation();
  const std::vector<std::size_t> order = logOrder(layoutOfConfig(s.config), s.reports);
  ASSERT_EQ(order.size(), s.reports.size());
  const EpisodeReport& first = s.reports[order[0]];
  const EpisodeReport& second = s.reports[order[1]];
  const EpisodeReport& fifth = s.reports[order[4]];
  EXPECT_EQ(first.tier + first.policy + std::to_string(first.scene), "1random0");
  EXPECT_EQ(second.tier + second.policy + std::to_string(second.scene), "1random1");
  EXPECT_EQ(fifth.tier + fifth.policy + std::to_string(fifth.scene), "1pull0");
}

TEST(EvalShards, AShardGeneratesItsScenesWithTheWholeRunsSeeds) {
  EvalOptions o;
  o.tiers = {Tier::One};
  o.scenes = 5;
  o.seed = 7;
  o.shard = Shard{2, 2};
  const EvalScenes scenes = evalScenes(o, defaultCell());
  ASSERT_EQ(scenes.sets.size(), 1U);
  EXPECT_EQ(scenes.indices[0], (std::vector<int>{1, 3}));
  EXPECT_EQ(scenes.tiers[0], Tier::One);
  const SceneSet whole = generateTierScenes(Tier::One, 5, 7);
  ASSERT_EQ(scenes.sets[0].scenes.size(), 2U);
  EXPECT_EQ(scenes.sets[0].seeds, (std::vector<std::uint64_t>{whole.seeds[1], whole.seeds[3]}));
  EXPECT_EQ(scenes.sets[0].scenes[1], whole.scenes[3]);
  EXPECT_EQ(scenes.sets[0].label, "1");
}

TEST(EvalShards, MergedShardsAreTheWholeEvaluation) {
  const SmallEvaluation& s = smallEvaluation();
  const MergedEvaluation merged = mergeShards(shards(3), false);
  expectSameRows(merged.rows, s.evaluation.rows);
  ASSERT_EQ(merged.episodes.size(), s.reports.size());
  for (std::size_t i = 0; i < s.reports.size(); ++i)
    EXPECT_EQ(episodeJson(merged.episodes[i]), episodeJson(s.reports[i])) << i;
  EXPECT_TRUE(merged.config["shard"].is_null());
  EXPECT_EQ(merged.config["merged_from"].size(), 3U);
  EXPECT_EQ(merged.config["merged_from"][1]["shard"], "2/3");
  EXPECT_TRUE(merged.missing_shards.empty());
  // Shards in any order, and more shards than scenes (shards 5 and 6 of 6 hold none).
  std::vector<ShardInput> reversed = shards(3);
  std::reverse(reversed.begin(), reversed.end());
  expectSameRows(mergeShards(std::move(reversed), false).rows, s.evaluation.rows);
  std::vector<ShardInput> six = shards(6);
  six.resize(4);
  expectSameRows(mergeShards(std::move(six), false).rows, s.evaluation.rows);
}

TEST(EvalShards, MergeRefusesShardsThatDoNotFit) {
  std::vector<ShardInput> inputs = shards(3);
  inputs[1].config["seed"] = 8;
  EXPECT_EQ(mergeError(inputs),
            "shard-2.json: not a shard of the evaluation shard-1.json is one of: 'seed' is 8 there "
            "and 7 in shard-1.json");

  inputs = shards(3);
  inputs[2] = shardInputOfJson("four.json", shardDocument(3, 4));
  EXPECT_EQ(mergeError(inputs),
            "four.json is shard 3/4, but shard-1.json is shard 1/3: shards of different counts");

  inputs = shards(3);
  inputs.push_back(shardInputOfJson("again.json", shardDocument(2, 3)));
  EXPECT_EQ(mergeError(inputs), "again.json and shard-2.json are both shard 2/3");

  inputs = shards(3);
  inputs.erase(inputs.begin() + 1);
  EXPECT_EQ(mergeError(inputs),
            "shard 2/3 is missing (the files are shards 1, 3 of 3); add its file, or --partial to "
            "merge without it");
  const MergedEvaluation partial = mergeShards(inputs, true);
  EXPECT_EQ(partial.missing_shards, (std::vector<int>{2}));
  EXPECT_EQ(partial.rows.front().scenes, 3);  // scenes 0, 2 and 3 of 4

  inputs = shards(3);
  inputs[0].episodes.push_back(inputs[1].episodes.front());
  EXPECT_THAT(
      mergeError(inputs),
      HasSubstr("shard-1.json: scene 1 of '1' with random (bin delay 0.0 s) is not in shard 1/3"));

  inputs = shards(3);
  inputs[0].episodes.pop_back();
  EXPECT_EQ(mergeError(inputs),
            "shard-1.json: 11 episodes, but shard 1/3 of its configuration has 12");

  inputs = shards(3);
  inputs[0].episodes.back() = inputs[0].episodes.front();
  EXPECT_THAT(
      mergeError(inputs),
      HasSubstr("shard-1.json: scene 0 of '1' with random (bin delay 0.0 s) is there twice"));
}

TEST(EvalShards, MergeAllowsAnotherThreadCount) {
  std::vector<ShardInput> inputs = shards(2);
  inputs[1].config["threads"] = 16;
  EXPECT_EQ(mergeError(inputs), "");
}

TEST(EvalShards, MergeRefusesJsonWithoutEpisodes) {
  Json old = shardDocument(1, 1);
  old.erase("episodes");
  EXPECT_THAT(errorOf([&] { shardInputOfJson("old.json", old); }),
              HasSubstr("old.json: no 'episodes'"));
  EXPECT_THAT(errorOf([&] { shardInputOfJson("list.json", Json::array()); }),
              HasSubstr("list.json: expected what busboy-eval --json writes"));
}

}  // namespace
}  // namespace busboy
