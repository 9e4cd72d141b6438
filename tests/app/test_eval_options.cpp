#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cell_file_lines.h"
#include "eval/eval_options.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

TEST(EvalOptions, DefaultsRunEveryTierWithThePaperPolicies) {
  const EvalParse parsed = parseEvalOptions({});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  EXPECT_EQ(parsed.options.tiers.size(), allTiers().size());
  EXPECT_EQ(parsed.options.policies, (std::vector<std::string>{"random", "pull", "stack"}));
  EXPECT_EQ(parsed.options.scenes, 100);
  EXPECT_EQ(parsed.options.seed, 1u);
  EXPECT_TRUE(parsed.options.noise);
}

TEST(EvalOptions, ParsesEveryOption) {
  const EvalParse parsed = parseEvalOptions(
      {"--tiers", "0-cups,2", "--policies", "stack,random", "--scenes", "7", "--seed", "99",
       "--noise", "off", "--threads", "3", "--json", "a.json", "--csv", "a.csv", "--no-progress"});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  const EvalOptions& o = parsed.options;
  EXPECT_EQ(o.tiers, (std::vector<Tier>{Tier::Cups0, Tier::Two}));
  EXPECT_EQ(o.policies, (std::vector<std::string>{"stack", "random"}));
  EXPECT_EQ(o.scenes, 7);
  EXPECT_EQ(o.seed, 99u);
  EXPECT_FALSE(o.noise);
  EXPECT_EQ(o.threads, 3);
  EXPECT_EQ(o.json_file, "a.json");
  EXPECT_EQ(o.csv_file, "a.csv");
  EXPECT_FALSE(o.progress);
}

TEST(EvalOptions, ParsesTheKinematicOptions) {
  const EvalParse parsed =
      parseEvalOptions({"--bin-delay", "0,3,5", "--arm", "ur5e", "--urdf", "cell.urdf",
                        "--mesh-path", "a", "--mesh-path", "b", "--paper", "--calibrate"});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  const EvalOptions& o = parsed.options;
  EXPECT_EQ(o.time_model, "kinematic");
  EXPECT_EQ(o.bin_delays, (std::vector<double>{0.0, 3.0, 5.0}));
  EXPECT_EQ(o.arm, "ur5e");
  EXPECT_EQ(o.urdf_file, "cell.urdf");
  EXPECT_EQ(o.mesh_paths, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(o.paper);
  EXPECT_TRUE(o.calibrate);
  EXPECT_EQ(parseEvalOptions({"--time-model", "simple"}).options.time_model, "simple");
  EXPECT_EQ(parseEvalOptions({"--devices", "twin"}).options.devices, "twin");
  EXPECT_TRUE(parseEvalOptions({"--devices", "twin", "--perception", "on"}).options.perception);
  EXPECT_FALSE(parseEvalOptions({}).options.perception);
  EXPECT_EQ(parseEvalOptions({}).options.drop_penalty_s, 60.0);
  EXPECT_EQ(parseEvalOptions({"--drop-penalty", "12.5"}).options.drop_penalty_s, 12.5);
}

TEST(EvalOptions, SceneFileReplacesTheTiers) {
  const EvalParse parsed = parseEvalOptions({"--scene", "table.json"});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  EXPECT_TRUE(parsed.options.tiers.empty());
  EXPECT_EQ(parsed.options.scene_file, "table.json");
}

TEST(EvalOptions, ParsesTheShardAndTheDatabase) {
  const EvalParse parsed = parseEvalOptions({"--shard", "2/3", "--db", "runs.sqlite"});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  EXPECT_EQ(parsed.options.shard, (Shard{2, 3}));
  EXPECT_EQ(parsed.options.db_file, "runs.sqlite");
  EXPECT_EQ(parseEvalOptions({"--shard", "1/1"}).options.shard, (Shard{1, 1}));
  EXPECT_FALSE(parseEvalOptions({}).options.shard.has_value());
  EXPECT_FALSE(parseEvalOptions({}).options.db_file.has_value());
}

TEST(EvalOptions, AShardHoldsEveryNthScene) {
  const Shard second_of_three{2, 3};
  std::vector<int> held;
  for (int i = 0; i < 8; ++i) {
    if (second_of_three.holds(i)) held.push_back(i);
  }
  EXPECT_EQ(held, (std::vector<int>{1, 4, 7}));
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(Shard{}.holds(i));
}

TEST(EvalOptions, MergeTakesTheFilesAfterIt) {
  const EvalParse parsed = parseEvalOptions({"--merge", "a.json", "b.sqlite", "c.json", "--json",
                                             "all.json", "--db", "all.sqlite", "--partial"});
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  const EvalOptions& o = parsed.options;
  EXPECT_EQ(o.merge_inputs, (std::vector<std::string>{"a.json", "b.sqlite", "c.json"}));
  EXPECT_EQ(o.json_file, "all.json");
  EXPECT_EQ(o.db_file, "all.sqlite");
  EXPECT_TRUE(o.partial);
  // Options may come first; a file after another option is no input of the merge.
  EXPECT_EQ(parseEvalOptions({"--paper", "--merge", "a.json"}).options.merge_inputs,
            (std::vector<std::string>{"a.json"}));
  EXPECT_EQ(parseEvalOptions({"--merge", "a.json", "--paper", "b.json"}).error,
            "unknown argument 'b.json' (see --help)");
  // After "--" even --merge is a plain argument.
  EXPECT_EQ(parseEvalOptions({"--", "--merge", "a.json"}).error,
            "unknown argument '--merge' (see --help)");
}

struct BadArguments {
  std::vector<std::string> args;
  std::string message;
};

class EvalOptionsRejects : public ::testing::TestWithParam<BadArguments> {};

TEST_P(EvalOptionsRejects, WithAMessageNamingTheProblem) {
  const EvalParse parsed = parseEvalOptions(GetParam().args);
  EXPECT_THAT(parsed.error, HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, EvalOptionsRejects,
    ::testing::Values(
        BadArguments{{"--tiers", "3"}, "unknown tier '3'"},
        BadArguments{{"--policies", "greedy"}, "unknown policy 'greedy'"},
        BadArguments{{"--policies", "stack,stack"}, "'stack' is listed twice"},
        BadArguments{{"--scenes", "0"}, "--scenes: expected a whole number"},
        BadArguments{{"--scenes", "12x"}, "got '12x'"},
        BadArguments{{"--seed", "-1"}, "--seed: expected"},
        BadArguments{{"--noise", "maybe"}, "expected on or off, got 'maybe'"},
        BadArguments{{"--threads", "0"}, "--threads"},
        BadArguments{{"--scenes"}, "--scenes needs a value"},
        BadArguments{{"--frobnicate"}, "unknown argument '--frobnicate'"},
        BadArguments{{"--scene", "a.json", "--tiers", "1"}, "exclude each other"},
        BadArguments{{"--bin-delay", "-3"}, "--bin-delay: expected seconds"},
        BadArguments{{"--time-model", "fast"}, "expected kinematic or simple, got 'fast'"},
        BadArguments{{"--devices", "robot"}, "--devices: expected direct or twin, got 'robot'"},
        BadArguments{{"--devices", "twin", "--time-model", "simple"}, "--devices twin needs"},
        BadArguments{{"--arm", "ur10"}, "--arm: expected ur5 or ur5e, got 'ur10'"},
        BadArguments{{"--drop-penalty", "-1"},
                     "--drop-penalty: expected seconds from 0 to 3600, got '-1'"},
        BadArguments{{"--perception", "yes"}, "--perception: expected on or off, got 'yes'"},
        BadArguments{{"--perception", "on"}, "--perception on needs --devices twin"},
        BadArguments{{"--calibrate", "--time-model", "simple"}, "--calibrate needs"},
        BadArguments{{"--calibrate", "--scene", "a.json"}, "--calibrate runs on the paper's tiers"},
        BadArguments{{"--tiers", "1,banquet"}, "--tiers banquet needs --time-model simple"},
        BadArguments{{"--shard", "1"},
                     "--shard: expected K/N with whole numbers 1 <= K <= N, got '1'"},
        BadArguments{{"--shard", "1/0"}, "got '1/0'"},
        BadArguments{{"--shard", "-1/3"}, "got '-1/3'"},
        BadArguments{{"--shard", "1/3/5"}, "got '1/3/5'"},
        BadArguments{{"--shard"}, "--shard needs a value"},
        BadArguments{{"--calibrate", "--shard", "1/2"},
                     "--calibrate runs every scene, not a --shard"},
        BadArguments{{"--calibrate", "--db", "a.sqlite"},
                     "--calibrate writes no episodes, so no --db"},
        BadArguments{{"--merge", "a.json", "--scenes", "3"}, "--scenes does not go with --merge"},
        BadArguments{{"--merge", "a.json", "--shard", "1/2"}, "--shard does not go with --merge"},
        BadArguments{{"--merge", "a.json", "--merge", "b.json"}, "--merge: given more than once"},
        BadArguments{{"--partial"}, "--partial needs --merge"}));

TEST(EvalOptions, WordsABadShardInFull) {
  EXPECT_EQ(parseEvalOptions({"--shard", "0/3"}).error,
            "--shard: expected K/N with whole numbers 1 <= K <= N, got '0/3'");
  EXPECT_EQ(parseEvalOptions({"--shard", "3/2"}).error,
            "--shard: expected K/N with whole numbers 1 <= K <= N, got '3/2'");
  EXPECT_EQ(parseEvalOptions({"--shard", "a/b"}).error,
            "--shard: expected K/N with whole numbers 1 <= K <= N, got 'a/b'");
  EXPECT_EQ(parseEvalOptions({"--merge"}).error, "--merge needs the files to merge (see --help)");
  EXPECT_EQ(parseEvalOptions({"--merge", "a.json", "--tiers", "1"}).error,
            "--tiers does not go with --merge (the files hold their configuration)");
}

TEST(EvalOptions, RefusesAnOptionGivenTwiceButRepeatsMeshPaths) {
  EXPECT_EQ(parseEvalOptions({"--scenes", "3", "--scenes", "5"}).error,
            "--scenes: given more than once ('3', then '5')");
  EXPECT_EQ(parseEvalOptions({"--paper", "--paper"}).error, "--paper: given more than once");
  EXPECT_EQ(parseEvalOptions({"--mesh-path", "a", "--mesh-path", "b"}).error, "");
}

TEST(EvalOptions, HelpWinsOverBadOptions) {
  const EvalParse parsed = parseEvalOptions({"--scenes", "0", "--fast", "--help"});
  EXPECT_EQ(parsed.error, "");
  EXPECT_TRUE(parsed.options.help);
}

TEST(EvalOptions, WordsEachProblemInFull) {
  EXPECT_EQ(parseEvalOptions({"--fast"}).error, "unknown argument '--fast' (see --help)");
  EXPECT_EQ(parseEvalOptions({"table.json"}).error, "unknown argument 'table.json' (see --help)");
  EXPECT_EQ(parseEvalOptions({"--scenes"}).error, "--scenes needs a value (see --help)");
  EXPECT_EQ(parseEvalOptions({"--bin-delay", "0,soon"}).error,
            "--bin-delay: expected seconds from 0 to 3600, got 'soon'");
  EXPECT_EQ(parseEvalOptions({"--policies", "greedy"}).error,
            "--policies: unknown policy 'greedy' (expected random, pull, stack or consolidate)");
  EXPECT_EQ(parseEvalOptions({"--seed", "-1"}).error,
            "--seed: expected a non-negative whole number, got '-1'");
  EXPECT_EQ(parseEvalOptions({"--no-progress=yes"}).error,
            "--no-progress: takes no value, got 'yes'");
}

TEST(EvalOptions, HelpListsEveryOption) {
  const std::string help = evalHelpText();
  for (const char* option :
       {"--tiers",      "--scene",        "--policies",  "--scenes", "--seed",       "--noise",
        "--threads",    "--json",         "--csv",       "--help",   "--time-model", "--bin-delay",
        "--arm",        "--urdf",         "--mesh-path", "--paper",  "--calibrate",  "--devices",
        "--perception", "--drop-penalty", "--shard",     "--db",     "--merge",      "--partial"}) {
    EXPECT_THAT(help, HasSubstr(option));
  }
}

TEST(EvalOptions, ReadsTheCellFileAtStartUp) {
  const std::string good = test::writeCellFile("eval-cell.json", [](nlohmann::json& doc) {
    doc["robot"]["base_in_table"]["translation"] = {0.0, -0.44, 0.0};
  });
  const EvalParse parsed = parseEvalOptions({"--cell", good, "--tiers", "1"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.cell_file, good);
  EXPECT_EQ(cli::loadToolCell(parsed.options.cell_file).file.cell.robot_base, (Vec2{0.0, -0.44}));
  const std::string bad = test::badCellFile();
  EXPECT_EQ(test::startUpMessage(parseEvalOptions({"--cell", bad}).options.cell_file),
            test::badCellMessage(bad));
  EXPECT_EQ(parseEvalOptions({"--cell", good, "--arm", "ur5e"}).error,
            "--arm and --cell: the cell file names the arm (robot.arm); give one of them");
  EXPECT_EQ(parseEvalOptions({"--merge", "a.json", "--cell", good}).error,
            "--cell does not go with --merge (the files hold their configuration)");
  EXPECT_THAT(evalHelpText(), HasSubstr("--cell FILE"));
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace busboy
