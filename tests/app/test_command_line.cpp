// The command-line glue every tool shares: how CLI11's reading of a line becomes the targets'
// values and the project's messages.
#include <gtest/gtest.h>

#include "cli/command_line.h"

namespace busboy::cli {
namespace {

// A tool with one of each kind of option, as the real tools bind them.
struct Tool {
  bool help = false;
  bool version = false;
  bool quiet = false;
  bool progress = true;
  int scenes = 100;
  std::optional<std::string> json;
  std::vector<std::string> mesh_paths;
  std::string frame;
};

struct Parsed {
  Tool tool;
  std::string error;
  bool scenes_given = false;
};

Parsed parse(const std::vector<std::string>& args, bool with_positional = false) {
  Parsed parsed;
  Tool& t = parsed.tool;
  CommandLine line(t.help, t.version);
  line.flag("--quiet", t.quiet);
  line.flag("--no-progress", t.progress, false);
  line.option("--scenes", t.scenes, count(1));
  line.option("--json", t.json);
  line.repeatable("--mesh-path", t.mesh_paths);
  if (with_positional) line.positional("frame", t.frame);
  parsed.error = line.parse(args);
  parsed.scenes_given = line.given("--scenes");
  return parsed;
}

TEST(CommandLine, VersionIsAskedForLikeHelpAndWinsOverProblems) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--version"}, {"--fast", "--version"}, {"--scenes", "0", "--version"}}) {
    const Parsed parsed = parse(args);
    EXPECT_EQ(parsed.error, "") << args.front();
    EXPECT_TRUE(parsed.tool.version) << args.front();
    EXPECT_FALSE(parsed.tool.help) << args.front();
  }
  EXPECT_FALSE(parse({}).tool.version);
}

TEST(CommandLine, AbsentOptionsKeepTheirDefaults) {
  const Parsed parsed = parse({});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.tool.scenes, 100);
  EXPECT_FALSE(parsed.tool.json);
  EXPECT_FALSE(parsed.tool.quiet);
  EXPECT_TRUE(parsed.tool.progress);
  EXPECT_FALSE(parsed.tool.help);
  EXPECT_FALSE(parsed.scenes_given);
}

TEST(CommandLine, ReadsFlagsValuesAndRepeatableOptions) {
  const Parsed parsed = parse({"--quiet", "--scenes", "7", "--no-progress", "--json", "out.json",
                               "--mesh-path", "a", "--mesh-path", "b"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_TRUE(parsed.tool.quiet);
  EXPECT_FALSE(parsed.tool.progress);
  EXPECT_EQ(parsed.tool.scenes, 7);
  EXPECT_EQ(parsed.tool.json, "out.json");
  EXPECT_EQ(parsed.tool.mesh_paths, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(parsed.scenes_given);
}

TEST(CommandLine, TakesAValueAfterAnEqualsSign) {
  const Parsed parsed = parse({"--scenes=12", "--json=x.json"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.tool.scenes, 12);
  EXPECT_EQ(parsed.tool.json, "x.json");
}

TEST(CommandLine, TakesTheNextArgumentAsTheValueWhateverItLooksLike) {
  const Parsed parsed = parse({"--json", "--scenes"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.tool.json, "--scenes");
  EXPECT_EQ(parsed.tool.scenes, 100);
}

TEST(CommandLine, NamesAnUnknownOption) {
  EXPECT_EQ(parse({"--fast"}).error, "unknown argument '--fast' (see --help)");
  EXPECT_EQ(parse({"-x"}).error, "unknown argument '-x' (see --help)");
  EXPECT_EQ(parse({"--fast=1"}).error, "unknown argument '--fast=1' (see --help)");
}

TEST(CommandLine, NamesAStrayPositionalArgument) {
  EXPECT_EQ(parse({"--scenes", "3", "extra"}).error, "unknown argument 'extra' (see --help)");
  EXPECT_EQ(parse({"a", "b"}, true).error, "unknown argument 'b' (see --help)");
}

TEST(CommandLine, NamesAnOptionWithoutItsValue) {
  EXPECT_EQ(parse({"--scenes"}).error, "--scenes needs a value (see --help)");
  EXPECT_EQ(parse({"--quiet", "--json"}).error, "--json needs a value (see --help)");
  EXPECT_EQ(parse({"--scenes="}).error, "--scenes needs a value (see --help)");
}

TEST(CommandLine, NamesTheOptionAndTheValueItCannotRead) {
  EXPECT_EQ(parse({"--scenes", "0"}).error,
            "--scenes: expected a whole number of at least 1, got '0'");
  EXPECT_EQ(parse({"--scenes=many"}).error,
            "--scenes: expected a whole number of at least 1, got 'many'");
}

TEST(CommandLine, RefusesAnOptionGivenTwice) {
  EXPECT_EQ(parse({"--scenes", "3", "--scenes", "5"}).error,
            "--scenes: given more than once ('3', then '5')");
  EXPECT_EQ(parse({"--json", "a", "--json=b"}).error,
            "--json: given more than once ('a', then 'b')");
  EXPECT_EQ(parse({"--quiet", "--quiet"}).error, "--quiet: given more than once");
}

TEST(CommandLine, RefusesAValueForAFlag) {
  EXPECT_EQ(parse({"--quiet=yes"}).error, "--quiet: takes no value, got 'yes'");
}

TEST(CommandLine, ReportsTheFirstProblemInTheOrderGiven) {
  EXPECT_EQ(parse({"--scenes", "0", "--scenes", "x"}).error,
            "--scenes: expected a whole number of at least 1, got '0'");
  EXPECT_EQ(parse({"--quiet=1", "--scenes", "0"}).error, "--quiet: takes no value, got '1'");
}

TEST(CommandLine, ReportsAnUnknownArgumentBeforeAnyValue) {
  // An unknown option may have been meant to take the argument after it, which shifts the rest.
  EXPECT_EQ(parse({"--scenes", "0", "--fast"}).error, "unknown argument '--fast' (see --help)");
  EXPECT_EQ(parse({"--fast", "--scenes"}).error, "unknown argument '--fast' (see --help)");
}

TEST(CommandLine, HelpWinsOverEveryProblem) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"-h"},
                                             {"--help"},
                                             {"--fast", "--help"},
                                             {"--scenes", "0", "-h"},
                                             {"-h", "--scenes"},
                                             {"-h", "-h"}}) {
    const Parsed parsed = parse(args);
    EXPECT_EQ(parsed.error, "") << args.back();
    EXPECT_TRUE(parsed.tool.help) << args.back();
  }
}

TEST(CommandLine, ReadsThePositionalArgument) {
  const Parsed parsed = parse({"--json", "out.json", "frames/one"}, true);
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.tool.frame, "frames/one");
  EXPECT_EQ(parsed.tool.json, "out.json");
}

TEST(CommandLine, DoubleDashEndsTheOptions) {
  const Parsed parsed = parse({"--scenes", "2", "--", "-odd-folder"}, true);
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.tool.frame, "-odd-folder");
  EXPECT_EQ(parse({"--"}).error, "");
  EXPECT_EQ(parse({"--", "x"}).error, "unknown argument 'x' (see --help)");
}

TEST(CommandLine, WordsWhatIsRequired) {
  EXPECT_EQ(required("--out"), "--out is required (see --help)");
}

}  // namespace
}  // namespace busboy::cli
