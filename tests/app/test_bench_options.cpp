// busboy-perception-bench's command line: every option read, and the message for each bad line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bad_line.h"
#include "perception_bench/bench_options.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

using test::BadLine;

TEST(BenchOptions, DefaultsRunEveryTier) {
  const BenchParse parsed = parseBenchOptions({});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.tiers.size(), allTiers().size());
  EXPECT_EQ(parsed.options.scenes, 60);
  EXPECT_EQ(parsed.options.seed, 1u);
  EXPECT_TRUE(parsed.options.noise);
  EXPECT_TRUE(parsed.options.progress);
  EXPECT_FALSE(parsed.options.failures);
  EXPECT_FALSE(parsed.options.json);
}

TEST(BenchOptions, ReadsEveryOption) {
  const BenchParse parsed =
      parseBenchOptions({"--tiers", "0-cups,2", "--scenes", "4", "--seed", "9", "--noise", "off",
                         "--failures", "bad", "--json", "p.json", "--no-progress"});
  ASSERT_EQ(parsed.error, "");
  const BenchOptions& o = parsed.options;
  EXPECT_EQ(o.tiers, (std::vector<Tier>{Tier::Cups0, Tier::Two}));
  EXPECT_EQ(o.scenes, 4);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_FALSE(o.noise);
  EXPECT_EQ(o.failures, "bad");
  EXPECT_EQ(o.json, "p.json");
  EXPECT_FALSE(o.progress);
  EXPECT_TRUE(parseBenchOptions({"-h", "--scenes", "0"}).options.help);
  EXPECT_THAT(benchHelpText(), HasSubstr("Usage: busboy-perception-bench"));
}

TEST(BenchOptions, TheD455sArtifactsAndVariedCutleryAreOnUnlessSwitchedOff) {
  const BenchOptions defaults = parseBenchOptions({}).options;
  EXPECT_TRUE(defaults.artifacts);
  EXPECT_TRUE(defaults.varied_utensils);
  EXPECT_TRUE(defaults.without.empty());
  EXPECT_FALSE(defaults.cell_file);
  const BenchParse parsed = parseBenchOptions(
      {"--artifacts", "on", "--without", "metal,thin", "--utensils", "plain", "--cell", "c.json"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.without, (std::vector<std::string>{"metal", "thin"}));
  EXPECT_FALSE(parsed.options.varied_utensils);
  EXPECT_EQ(parsed.options.cell_file, "c.json");
  EXPECT_FALSE(parseBenchOptions({"--artifacts", "off"}).options.artifacts);
  EXPECT_THAT(benchHelpText(), HasSubstr("--without LIST"));
  EXPECT_THAT(benchHelpText(), HasSubstr("--cell FILE"));
}

class BenchOptionsRejects : public ::testing::TestWithParam<BadLine> {};

TEST_P(BenchOptionsRejects, WithTheMessage) {
  EXPECT_EQ(parseBenchOptions(GetParam().args).error, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, BenchOptionsRejects,
    ::testing::Values(
        BadLine{{"--scenes", "many"},
                "--scenes: expected a whole number of at least 1, got 'many'"},
        BadLine{{"--seed", "-1"}, "--seed: expected a non-negative whole number, got '-1'"},
        BadLine{{"--noise", "maybe"}, "--noise: expected on or off, got 'maybe'"},
        BadLine{{"--tiers", "9"},
                "--tiers: unknown tier '9' (expected all or 0-cups, 0-bowls, 0-utensils, 1, 2)"},
        BadLine{{"--fast"}, "unknown argument '--fast' (see --help)"},
        BadLine{{"scenes"}, "unknown argument 'scenes' (see --help)"},
        BadLine{{"--failures"}, "--failures needs a value (see --help)"},
        BadLine{{"--no-progress", "--no-progress"}, "--no-progress: given more than once"},
        BadLine{{"--seed", "1", "--seed", "2"}, "--seed: given more than once ('1', then '2')"},
        BadLine{{"--utensils", "silver"}, "--utensils: expected varied or plain, got 'silver'"},
        BadLine{{"--artifacts", "off", "--without", "thin"},
                "--without: switches artefacts off one by one, so it needs --artifacts on"}));

}  // namespace
}  // namespace busboy
