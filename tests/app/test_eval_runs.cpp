// busboy-eval end to end, the executable run in a temporary folder: --db writes the episodes its
// --json lists, as batch runs; the shards' episodes are the unsharded run's, row for row; and a
// merge of the shards' JSON files or databases prints and writes the unsharded run's table.
#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "../support/temp_dir.h"
#include "../support/text_file.h"
#include "model/scene_file.h"
#include "run_log.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using busboy::test::readText;

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;

// Small and quick, yet with stacks (tier 2), noise (failures) and the optimum.
const std::string kEvaluation = "--tiers 1,2 --scenes 4 --seed 5 --threads 2 --no-progress";

struct Ran {
  int code = -1;
  std::string out;  // standard output
  std::string err;
};

Json readJson(const fs::path& file) { return Json::parse(readText(file)); }

class EvalRuns : public ::testing::Test {
 protected:
  // busboy-eval with `args`, in the test's folder.
  Ran eval(const std::string& args) {
    const fs::path out = dir_.path() / "stdout.txt";
    const fs::path err = dir_.path() / "stderr.txt";
    const std::string command = "cd '" + dir_.path().string() + "' && '" BUSBOY_EVAL "' " + args +
                                " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    return Ran{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
  }

  // The evaluation whole, and its shards K/3, each with --json and --db.
  void runWholeAndShards() {
    whole_ = eval(kEvaluation + " --json whole.json --db whole.sqlite");
    ASSERT_EQ(whole_.code, 0) << whole_.err;
    for (int k = 1; k <= 3; ++k) {
      const std::string shard = "shard-" + std::to_string(k);
      const Ran ran = eval(kEvaluation + " --shard " + std::to_string(k) + "/3 --json " + shard +
                           ".json --db " + shard + ".sqlite");
      ASSERT_EQ(ran.code, 0) << ran.err;
      EXPECT_THAT(ran.out, HasSubstr("shard " + std::to_string(k) + " of 3"));
    }
  }

  fs::path file(const std::string& name) const { return dir_.path() / name; }

  test::TempDir dir_;
  Ran whole_;
};

// An episode's place: tier, scene, policy.
using Place = std::tuple<std::string, int, std::string>;

Place placeOf(const Json& episode) {
  return {episode["tier"].get<std::string>(), episode["scene"].get<int>(),
          episode["policy"].get<std::string>()};
}

std::vector<Json> sortedEpisodes(std::vector<Json> episodes) {
  std::sort(episodes.begin(), episodes.end(),
            [](const Json& a, const Json& b) { return placeOf(a) < placeOf(b); });
  return episodes;
}

// Everything the log keeps of an evaluation's run but its id and times.
void expectSameRun(const LoggedRun& a, const LoggedRun& b, const RunLog& log_a,
                   const RunLog& log_b) {
  EXPECT_EQ(std::tie(a.policy, a.seed, a.scene, a.cell, a.source, a.tier, a.scene_index,
                     a.table_label, a.status),
            std::tie(b.policy, b.seed, b.scene, b.cell, b.source, b.tier, b.scene_index,
                     b.table_label, b.status));
  EXPECT_EQ(std::tie(a.time_s, a.opt, a.actions, a.trips, a.binned, a.dropped, a.left_on_table,
                     a.failures, a.cleared),
            std::tie(b.time_s, b.opt, b.actions, b.trips, b.binned, b.dropped, b.left_on_table,
                     b.failures, b.cleared));
  EXPECT_EQ(a.parameters, b.parameters);
  const std::vector<LoggedAction> actions_a = log_a.actions(a.id);
  const std::vector<LoggedAction> actions_b = log_b.actions(b.id);
  ASSERT_EQ(actions_a.size(), actions_b.size()) << a.table_label;
  for (std::size_t i = 0; i < actions_a.size(); ++i) {
    EXPECT_EQ(std::tie(actions_a[i].action, actions_a[i].reason, actions_a[i].measured_s,
                       actions_a[i].outcome, actions_a[i].started_s, actions_a[i].effects),
              std::tie(actions_b[i].action, actions_b[i].reason, actions_b[i].measured_s,
                       actions_b[i].outcome, actions_b[i].started_s, actions_b[i].effects));
  }
}

TEST_F(EvalRuns, TheDatabaseHoldsTheEpisodesOfTheJson) {
  const Ran ran =
      eval("--tiers 1,2 --scenes 3 --seed 5 --no-progress --json run.json --db run.sqlite");
  ASSERT_EQ(ran.code, 0) << ran.err;
  const Json json = readJson(file("run.json"));
  const RunLog log(file("run.sqlite"));
  std::vector<LoggedRun> runs = log.runs();
  std::reverse(runs.begin(), runs.end());  // oldest first: the order they were written in
  ASSERT_EQ(runs.size(), json["episodes"].size());
  std::map<Place, Json> episodes;
  for (const Json& e : json["episodes"]) episodes[placeOf(e)] = e;
  std::vector<Place> written;
  for (const LoggedRun& r : runs) {
    ASSERT_TRUE(r.tier.has_value());
    ASSERT_TRUE(r.scene_index.has_value());
    const std::string tier(toString(static_cast<Tier>(*r.tier)));
    const Place place{tier, *r.scene_index, r.policy};
    ASSERT_EQ(episodes.count(place), 1U) << r.table_label;
    const Json& e = episodes[place];
    EXPECT_EQ(r.seed, e["seed"].get<std::uint64_t>());
    EXPECT_EQ(r.time_s, e["time_s"].get<double>());
    EXPECT_EQ(r.opt, e["opt"].get<double>());
    EXPECT_EQ(r.actions, e["actions"].get<int>());
    EXPECT_EQ(r.trips, e["trips"].get<int>());
    EXPECT_EQ(r.binned, e["binned"].get<int>());
    EXPECT_EQ(r.dropped, e["dropped"].get<int>());
    EXPECT_EQ(r.left_on_table, e["left_on_table"].get<int>());
    EXPECT_EQ(r.failures, e["failures"].get<int>());
    EXPECT_EQ(r.cleared, e["cleared"].get<bool>());
    EXPECT_EQ(r.parameters["bin_delay_s"], e["bin_delay_s"]);
    EXPECT_EQ(r.parameters["scene_optimum"]["time_s"], e["optimal_time_s"]);
    EXPECT_EQ(r.parameters["scene_optimum"]["trips"], e["optimal_trips"]);
    EXPECT_EQ(r.table_label, "Tier " + tier + ", scene " + std::to_string(*r.scene_index));
    EXPECT_EQ(r.source, "batch");
    EXPECT_TRUE(r.simulated);
    EXPECT_EQ(r.status, "done");
    EXPECT_EQ(r.cell, "batch simulator");
    EXPECT_EQ(r.batch, json["config"]);
    EXPECT_EQ(parseScene(r.scene, "run.scene").state,
              generateScene(static_cast<Tier>(*r.tier), r.seed));
    // Every action the episode took, one after the other in run time.
    const std::vector<LoggedAction> actions = log.actions(r.id);
    ASSERT_EQ(static_cast<int>(actions.size()), r.actions) << r.table_label;
    double started_s = 0.0;
    for (const LoggedAction& a : actions) {
      EXPECT_EQ(a.started_s, started_s);
      EXPECT_EQ(a.decided_by, "auto");
      started_s += a.measured_s;
    }
    EXPECT_NEAR(started_s, r.time_s, 1e-9);
    written.push_back(place);
  }
  // In tier, policy, scene order (policies in the order given), whatever the threads did.
  std::vector<Place> expected;
  for (const std::string tier : {"1", "2"}) {
    for (const std::string policy : {"random", "pull", "stack"}) {
      for (int scene = 0; scene < 3; ++scene) expected.emplace_back(tier, scene, policy);
    }
  }
  EXPECT_EQ(written, expected);
  EXPECT_EQ(json["config"]["busboy"]["version"], BUSBOY_VERSION);
}

TEST_F(EvalRuns, TheShardsEpisodesAreTheWholeRunsRowForRow) {
  runWholeAndShards();
  const Json whole = readJson(file("whole.json"));
  std::vector<Json> union_of_shards;
  for (int k = 1; k <= 3; ++k) {
    const Json shard = readJson(file("shard-" + std::to_string(k) + ".json"));
    EXPECT_EQ(shard["config"]["shard"], (Json{{"index", k}, {"count", 3}}));
    for (const Json& e : shard["episodes"]) {
      EXPECT_EQ(e["scene"].get<int>() % 3, k - 1) << e.dump();
      union_of_shards.push_back(e);
    }
  }
  const std::vector<Json> whole_episodes(whole["episodes"].begin(), whole["episodes"].end());
  ASSERT_EQ(union_of_shards.size(), whole_episodes.size());
  const std::vector<Json> a = sortedEpisodes(union_of_shards);
  const std::vector<Json> b = sortedEpisodes(whole_episodes);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
}

TEST_F(EvalRuns, MergedShardsPrintAndWriteTheWholeRunsTable) {
  runWholeAndShards();
  const Ran merged =
      eval("--merge shard-3.json shard-1.json shard-2.json --json merged.json --csv merged.csv");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(merged.out, whole_.out);
  const Json whole = readJson(file("whole.json"));
  Json json = readJson(file("merged.json"));
  EXPECT_EQ(json["rows"], whole["rows"]);
  EXPECT_EQ(json["episodes"], whole["episodes"]);
  EXPECT_EQ(json["config"]["merged_from"].size(), 3U);
  EXPECT_EQ(json["config"]["merged_from"][0], (Json{{"file", "shard-3.json"}, {"shard", "3/3"}}));
  json["config"].erase("merged_from");
  EXPECT_EQ(json["config"], whole["config"]);
  // Shard 2 left out: refused, unless asked for.
  const Ran missing = eval("--merge shard-1.json shard-3.json");
  EXPECT_EQ(missing.code, 1);
  EXPECT_THAT(missing.err, HasSubstr("shard 2/3 is missing"));
  const Ran partial = eval("--merge shard-1.json shard-3.json --partial");
  EXPECT_EQ(partial.code, 0) << partial.err;
  EXPECT_THAT(partial.out, HasSubstr("--partial: without shard 2 of 3"));
  // Another evaluation's shard: refused, naming both files.
  ASSERT_EQ(
      eval("--tiers 1,2 --scenes 4 --seed 6 --no-progress --shard 2/3 --json other.json").code, 0);
  const Ran other = eval("--merge shard-1.json other.json shard-3.json");
  EXPECT_EQ(other.code, 1);
  EXPECT_THAT(
      other.err,
      HasSubstr("other.json: not a shard of the evaluation shard-1.json is one of: 'seed'"));
}

TEST_F(EvalRuns, MergedShardDatabasesAreTheWholeRunsDatabase) {
  runWholeAndShards();
  const Ran merged =
      eval("--merge shard-1.sqlite shard-2.sqlite shard-3.sqlite --db all.sqlite --json all.json");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(merged.out, whole_.out);
  const Json whole = readJson(file("whole.json"));
  const Json json = readJson(file("all.json"));
  EXPECT_EQ(json["rows"], whole["rows"]);
  EXPECT_EQ(json["episodes"], whole["episodes"]);
  const RunLog whole_log(file("whole.sqlite"));
  const RunLog all_log(file("all.sqlite"));
  const std::vector<LoggedRun> whole_runs = whole_log.runs();
  const std::vector<LoggedRun> all_runs = all_log.runs();
  ASSERT_EQ(all_runs.size(), whole_runs.size());
  for (std::size_t i = 0; i < all_runs.size(); ++i)
    expectSameRun(all_runs[i], whole_runs[i], all_log, whole_log);
  // Each copy keeps the configuration of the shard it ran in.
  EXPECT_EQ(all_runs.back().batch["shard"], (Json{{"index", 1}, {"count", 3}}));
  // Merging into one of the inputs would copy its runs into itself.
  const Ran into_input =
      eval("--merge shard-1.sqlite shard-2.sqlite shard-3.sqlite --db shard-2.sqlite");
  EXPECT_EQ(into_input.code, 1);
  EXPECT_THAT(into_input.err, HasSubstr("--db shard-2.sqlite is one of the files to merge"));
}

TEST_F(EvalRuns, MergedJsonWritesTheRunsWithoutTheirActions) {
  runWholeAndShards();
  const Ran merged = eval("--merge shard-1.json shard-2.json shard-3.json --db all.sqlite");
  ASSERT_EQ(merged.code, 0) << merged.err;
  const RunLog whole_log(file("whole.sqlite"));
  const RunLog all_log(file("all.sqlite"));
  const std::vector<LoggedRun> whole_runs = whole_log.runs();
  const std::vector<LoggedRun> all_runs = all_log.runs();
  ASSERT_EQ(all_runs.size(), whole_runs.size());
  for (std::size_t i = 0; i < all_runs.size(); ++i) {
    const LoggedRun& a = all_runs[i];
    const LoggedRun& b = whole_runs[i];
    EXPECT_EQ(std::tie(a.policy, a.seed, a.scene, a.tier, a.scene_index, a.table_label, a.time_s,
                       a.opt, a.failures),
              std::tie(b.policy, b.seed, b.scene, b.tier, b.scene_index, b.table_label, b.time_s,
                       b.opt, b.failures));
    EXPECT_TRUE(all_log.actions(a.id).empty());
  }
}

}  // namespace
}  // namespace busboy
