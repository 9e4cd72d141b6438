// busboy-detect's command line: the frame folder and the outputs, and the message for each bad
// line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bad_line.h"
#include "cell_file_lines.h"
#include "detect/detect_options.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

using test::BadLine;

TEST(DetectOptions, ReadsTheFrameAndTheOutputs) {
  const DetectParse parsed =
      parseDetectOptions({"frames/a", "--json", "a.json", "--annotate", "a.png"});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.frame, "frames/a");
  EXPECT_EQ(parsed.options.json, "a.json");
  EXPECT_EQ(parsed.options.annotate, "a.png");
  EXPECT_FALSE(parsed.options.help);
  const DetectParse plain = parseDetectOptions({"--annotate", "a.png", "frames/b"});
  ASSERT_EQ(plain.error, "");
  EXPECT_EQ(plain.options.frame, "frames/b");
  EXPECT_FALSE(plain.options.json);
}

TEST(DetectOptions, HelpNeedsNoFrame) {
  const DetectParse parsed = parseDetectOptions({"--help"});
  EXPECT_EQ(parsed.error, "");
  EXPECT_TRUE(parsed.options.help);
  EXPECT_THAT(detectHelpText(), HasSubstr("Usage: busboy-detect FRAME_DIR"));
  for (const char* option : {"--json", "--annotate", "--help"})
    EXPECT_THAT(detectHelpText(), HasSubstr(option));
}

class DetectOptionsRejects : public ::testing::TestWithParam<BadLine> {};

TEST_P(DetectOptionsRejects, WithTheMessage) {
  EXPECT_EQ(parseDetectOptions(GetParam().args).error, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, DetectOptionsRejects,
    ::testing::Values(BadLine{{}, "a frame folder is required (see --help)"},
                      BadLine{{"--json", "a.json"}, "a frame folder is required (see --help)"},
                      BadLine{{"frame", "--fast"}, "unknown argument '--fast' (see --help)"},
                      BadLine{{"frame", "other"}, "unknown argument 'other' (see --help)"},
                      BadLine{{"frame", "--json"}, "--json needs a value (see --help)"},
                      BadLine{{"frame", "--json", "a", "--json", "b"},
                              "--json: given more than once ('a', then 'b')"}));

TEST(DetectOptions, ReadsTheCellFileAtStartUp) {
  const std::string good = test::writeCellFile("detect-cell.json", [](nlohmann::json& doc) {
    doc["tableware"]["cups"][0]["rim_radius"] = 0.05;
  });
  const DetectParse parsed = parseDetectOptions({"frame", "--cell", good});
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.options.cell_file, good);
  EXPECT_EQ(cli::loadToolCell(parsed.options.cell_file).file.cell.tableware.cups[0].rim_radius,
            0.05);
  const std::string bad = test::badCellFile();
  EXPECT_EQ(test::startUpMessage(parseDetectOptions({"frame", "--cell", bad}).options.cell_file),
            test::badCellMessage(bad));
  EXPECT_EQ(test::startUpMessage(std::string("/nowhere/cell.json")),
            "/nowhere/cell.json: cannot open the cell file for reading");
  EXPECT_THAT(detectHelpText(), HasSubstr("--cell FILE"));
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace busboy
