// Batch evaluation and its reports: reproducible, and showing the paper's ordering of policies.
#include "sim/evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "../planning/scene_builders.h"
#include "sim/report.h"

namespace busboy {
namespace {

using test::model;
using ::testing::HasSubstr;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const EvaluationRow& row(const std::vector<EvaluationRow>& rows, const std::string& tier,
                         const std::string& policy) {
  for (const EvaluationRow& r : rows) {
    if (r.tier == tier && r.policy == policy) return r;
  }
  throw std::runtime_error("no row " + tier + "/" + policy);
}

// 20 scenes of each tier with noise off, evaluated once for the tests below.
const std::vector<EvaluationRow>& nominalRows() {
  static const std::vector<EvaluationRow> rows = [] {
    std::vector<SceneSet> sets;
    for (const Tier t : {Tier::Cups0, Tier::Bowls0, Tier::One, Tier::Two}) {
      sets.push_back(generateTierScenes(t, 20, 2024));
    }
    EvaluationSettings settings;
    settings.noise = NoiseModel::off();
    return evaluate(sets, settings, model(), SimpleTimeModel{});
  }();
  return rows;
}

TEST(Evaluation, GenerateTierScenesIsSeededPerScene) {
  const SceneSet a = generateTierScenes(Tier::One, 5, 77);
  const SceneSet b = generateTierScenes(Tier::One, 5, 77);
  EXPECT_EQ(a.label, "1");
  ASSERT_EQ(a.scenes.size(), 5U);
  ASSERT_EQ(a.seeds.size(), 5U);
  EXPECT_EQ(a.scenes, b.scenes);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_NE(a.seeds[0], a.seeds[1]);
  EXPECT_EQ(a.seeds[3], mixSeed(mixSeed(77, "1"), 3));
  EXPECT_EQ(a.scenes[3], generateScene(Tier::One, a.seeds[3]));
  const SceneSet r = repeatedScene("file", a.scenes[0], 3, 5);
  EXPECT_EQ(r.label, "file");
  ASSERT_EQ(r.scenes.size(), 3U);
  EXPECT_EQ(r.scenes[2], a.scenes[0]);
  EXPECT_NE(r.seeds[0], r.seeds[1]);
}

TEST(Evaluation, RowsDoNotDependOnTheThreadCount) {
  const std::vector<SceneSet> sets{generateTierScenes(Tier::One, 4, 3),
                                   generateTierScenes(Tier::Two, 4, 3)};
  EvaluationSettings one;
  one.threads = 1;
  EvaluationSettings two = one;
  two.threads = 2;
  std::size_t calls = 0;
  std::size_t last_done = 0;
  const auto a = evaluate(sets, one, model(), SimpleTimeModel{});
  const auto b = evaluate(sets, two, model(), SimpleTimeModel{}, [&](const EvaluationProgress& p) {
    ++calls;
    EXPECT_EQ(p.total, 24U);
    last_done = std::max(last_done, p.done);
  });
  EXPECT_EQ(calls, 24U);
  EXPECT_EQ(last_done, 24U);
  ASSERT_EQ(a.size(), 6U);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].tier, b[i].tier);
    EXPECT_EQ(a[i].policy, b[i].policy);
    EXPECT_EQ(a[i].scenes, b[i].scenes);
    EXPECT_EQ(a[i].time_s, b[i].time_s) << i;
    EXPECT_EQ(a[i].opt, b[i].opt) << i;
    EXPECT_EQ(a[i].failures, b[i].failures) << i;
    EXPECT_EQ(a[i].time_ratio, b[i].time_ratio) << i;
    EXPECT_EQ(a[i].opt_ratio, b[i].opt_ratio) << i;
    EXPECT_EQ(a[i].cleared, b[i].cleared) << i;
    EXPECT_EQ(a[i].trips, b[i].trips) << i;
    EXPECT_EQ(a[i].actions, b[i].actions) << i;
  }
  // Scene-set order, policies in the order given.
  EXPECT_EQ(a[0].tier, "1");
  EXPECT_EQ(a[0].policy, "random");
  EXPECT_EQ(a[1].policy, "pull");
  EXPECT_EQ(a[2].policy, "stack");
  EXPECT_EQ(a[3].tier, "2");
}

TEST(Evaluation, RandomIsItsOwnBaseline) {
  for (const EvaluationRow& r : nominalRows()) {
    ASSERT_TRUE(r.time_ratio.has_value());
    ASSERT_TRUE(r.opt_ratio.has_value());
    EXPECT_EQ(r.scenes, 20);
    if (r.policy != "random") continue;
    EXPECT_DOUBLE_EQ(*r.time_ratio, 1.0);
    EXPECT_DOUBLE_EQ(*r.opt_ratio, 1.0);
    EXPECT_DOUBLE_EQ(r.opt, 1.0) << "one item per trip without noise";
  }
}

TEST(Evaluation, WithoutNoiseEveryPolicyClearsEveryScene) {
  for (const std::string tier : {"0-cups", "1", "2"}) {
    for (const std::string policy : {"random", "pull", "stack"}) {
      const EvaluationRow& r = row(nominalRows(), tier, policy);
      EXPECT_DOUBLE_EQ(r.cleared, 1.0) << tier << "/" << policy;
      EXPECT_EQ(r.failures, 0) << tier << "/" << policy;
    }
  }
}

TEST(Evaluation, StackAndPullBeatRandomOnObjectsPerTrip) {
  for (const std::string tier : {"0-cups", "0-bowls", "1"}) {
    const double random = row(nominalRows(), tier, "random").opt;
    EXPECT_GE(row(nominalRows(), tier, "stack").opt, 1.8 * random) << tier;
    EXPECT_GE(row(nominalRows(), tier, "pull").opt, 1.5 * random) << tier;
    EXPECT_GE(*row(nominalRows(), tier, "stack").opt_ratio, 1.8) << tier;
    EXPECT_GT(*row(nominalRows(), tier, "stack").time_ratio, 1.0)
        << tier << ": fewer trips, less time";
  }
}

TEST(Evaluation, RatiosAreMissingWithoutARandomRow) {
  EvaluationSettings settings;
  settings.policies = {"stack"};
  settings.noise = NoiseModel::off();
  const auto rows =
      evaluate({generateTierScenes(Tier::Cups0, 2, 1)}, settings, model(), SimpleTimeModel{});
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_FALSE(rows[0].time_ratio);
  EXPECT_FALSE(rows[0].opt_ratio);
}

TEST(Report, MarkdownTableHasAHeaderAndOneLinePerRow) {
  const auto& rows = nominalRows();
  const std::vector<std::string> md = lines(markdownTable(rows));
  ASSERT_EQ(md.size(), rows.size() + 2);  // header, separator, rows
  EXPECT_THAT(md[0], HasSubstr("Tier"));
  EXPECT_THAT(md[0], HasSubstr("Policy"));
  EXPECT_THAT(md[0], HasSubstr("Objects per Trip"));
  EXPECT_THAT(md[1], HasSubstr("---"));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(md[i + 2].front(), '|');
    EXPECT_THAT(md[i + 2], HasSubstr("| " + rows[i].policy + " |"));
  }
  EXPECT_THAT(md[2], HasSubstr("0-cups"));
  EXPECT_THAT(md[2], HasSubstr("100%"));
}

TEST(Report, JsonHasTheConfigAndTheDocumentedKeys) {
  const auto& rows = nominalRows();
  const nlohmann::json config{{"seed", 2024}, {"noise", "off"}};
  const nlohmann::json j = evaluationJson(config, rows);
  EXPECT_EQ(j.at("config"), config);
  ASSERT_TRUE(j.at("rows").is_array());
  ASSERT_EQ(j.at("rows").size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& r = j["rows"][i];
    for (const char* key : {"tier", "policy", "scenes", "time_s", "opt", "failures", "time_ratio",
                            "opt_ratio", "cleared", "trips", "actions"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
    EXPECT_EQ(r.at("tier").get<std::string>(), rows[i].tier);
    EXPECT_EQ(r.at("policy").get<std::string>(), rows[i].policy);
    EXPECT_EQ(r.at("scenes").get<int>(), rows[i].scenes);
    EXPECT_DOUBLE_EQ(r.at("opt").get<double>(), rows[i].opt);
    EXPECT_DOUBLE_EQ(r.at("opt_ratio").get<double>(), *rows[i].opt_ratio);
  }
  EvaluationRow no_baseline;
  no_baseline.tier = "x";
  no_baseline.policy = "stack";
  const nlohmann::json k = evaluationJson(nlohmann::json::object(), {no_baseline});
  EXPECT_TRUE(k["rows"][0].at("time_ratio").is_null());
  EXPECT_TRUE(k["rows"][0].at("opt_ratio").is_null());
}

TEST(Report, CsvHasAHeaderAndOneLinePerRow) {
  const auto& rows = nominalRows();
  const std::vector<std::string> csv = lines(evaluationCsv(rows));
  ASSERT_EQ(csv.size(), rows.size() + 1);
  EXPECT_EQ(
      csv[0],
      "tier,bin_delay_s,policy,scenes,time_s,opt,failures,time_ratio,opt_ratio,cleared,trips,actions");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(csv[i + 1].rfind(rows[i].tier + ",0.0," + rows[i].policy + ",20,", 0), 0U)
        << csv[i + 1];
    EXPECT_EQ(std::count(csv[i + 1].begin(), csv[i + 1].end(), ','), 11);
  }
}

}  // namespace
}  // namespace busboy
