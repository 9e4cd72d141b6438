// busboy-frames' command line: both commands read, and the message for each bad line.
#include <gtest/gtest.h>

#include "frames/frames_options.h"

namespace busboy {
namespace {

TEST(FramesOptions, ReadsImport) {
  const FramesParse p = parseFramesOptions({"import", "export", "--out", "rec", "--intrinsics",
                                            "k.json", "--depth-scale", "0.0001", "--fps", "15"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.command, "import");
  EXPECT_EQ(p.options.source, "export");
  EXPECT_EQ(p.options.out, "rec");
  EXPECT_EQ(p.options.intrinsics, "k.json");
  EXPECT_DOUBLE_EQ(p.options.depth_scale, 0.0001);
  EXPECT_DOUBLE_EQ(p.options.fps, 15.0);
}

TEST(FramesOptions, ReadsInfo) {
  const FramesParse p = parseFramesOptions({"info", "rec"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.command, "info");
  EXPECT_EQ(p.options.source, "rec");
}

TEST(FramesOptions, VersionIsAskedForWithOrWithoutACommand) {
  EXPECT_TRUE(parseFramesOptions({"--version"}).options.version);
  EXPECT_EQ(parseFramesOptions({"--version"}).error, "");
  EXPECT_TRUE(parseFramesOptions({"info", "--version"}).options.version);
  EXPECT_EQ(parseFramesOptions({"import", "--version"}).error, "");  // not "SOURCE is required"
}

TEST(FramesOptions, BadLinesSayWhatIsWrong) {
  EXPECT_EQ(parseFramesOptions({}).error, "a command is required: import or info (see --help)");
  EXPECT_EQ(parseFramesOptions({"export"}).error,
            "unknown command 'export': import or info (see --help)");
  EXPECT_EQ(parseFramesOptions({"import", "src", "--intrinsics", "k.json"}).error,
            "--out is required (see --help)");
  EXPECT_EQ(parseFramesOptions({"import", "src", "--out", "r"}).error,
            "--intrinsics is required (see --help)");
  EXPECT_NE(parseFramesOptions({"import", "src", "--out", "r", "--intrinsics", "k", "--fps", "0"})
                .error.find("--fps"),
            std::string::npos);
  EXPECT_NE(parseFramesOptions({"info", "r", "--out", "x"}).error.find("--out"), std::string::npos);
  EXPECT_TRUE(parseFramesOptions({"--help"}).options.help);
  EXPECT_TRUE(parseFramesOptions({"import", "--help"}).options.help);
}

}  // namespace
}  // namespace busboy
