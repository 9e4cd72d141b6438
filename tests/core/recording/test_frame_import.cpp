// Frames exported by other software (rs-convert's and the RealSense Viewer's PNG pairs with the
// colour stream's intrinsics) turned into a recording, and each bad export refused by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "perception/rgbd_frame.h"
#include "recording/frame_import.h"
#include "recording/recording.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Export {
  Export()
      : dir(fs::temp_directory_path() /
            ("busboy-import-" + std::to_string(::getpid()) + "-" + std::to_string(n++))) {
    fs::remove_all(dir);
    fs::create_directories(dir / "src");
    std::ofstream(dir / "intrinsics.json")
        << R"({"width": 32, "height": 24, "ppx": 15.5, "ppy": 11.5, "fx": 30, "fy": 31})";
  }
  ~Export() { fs::remove_all(dir); }
  // One exported pair, written through the frame format and renamed as rs-convert names them.
  void pair(const std::string& colour_name, const std::string& depth_name,
            std::uint16_t depth_value) {
    RgbdFrame f;
    f.intrinsics = CameraIntrinsics{32, 24, 30.0, 31.0, 15.5, 11.5};
    f.color.assign(32 * 24 * 3, 0);
    for (std::size_t i = 0; i < f.color.size(); i += 3) f.color[i] = 200;  // red
    f.depth_mm.assign(32 * 24, depth_value);
    writeFrame(dir / "tmp", f);
    fs::rename(dir / "tmp" / "color.png", dir / "src" / colour_name);
    fs::rename(dir / "tmp" / "depth.png", dir / "src" / depth_name);
    fs::remove_all(dir / "tmp");
  }
  FrameImportOptions options() const {
    FrameImportOptions o;
    o.intrinsics = dir / "intrinsics.json";
    return o;
  }
  std::string refusal(const FrameImportOptions& o) const {
    try {
      (void)importFrames(dir / "src", dir / ("out" + std::to_string(outs++)), o);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(nothing thrown)";
  }
  fs::path dir;
  mutable int outs = 0;
  static inline int n = 0;
};

TEST(FrameImport, PairsBecomeARecordingWithTheirTimesAndValues) {
  Export e;
  e.pair("cam_Color_1000.000.png", "cam_Depth_1002.100.png", 830);
  e.pair("cam_Color_1033.333.png", "cam_Depth_1035.400.png", 831);
  const FrameImportResult r = importFrames(e.dir / "src", e.dir / "rec", e.options());
  EXPECT_EQ(r.frames, 2);
  EXPECT_TRUE(r.warnings.empty());
  const RecordingIndex index = readRecording(e.dir / "rec");
  ASSERT_EQ(index.frames.size(), 2u);
  EXPECT_NEAR(index.frames[1].t, 0.033333, 1e-6);  // from the colour file's name, in ms
  const RgbdFrame second = readFrame(index.folderOf(1));
  EXPECT_EQ(second.depth_mm[0], 831);
  EXPECT_EQ(second.color[0], 200);  // RGB, not the file's BGR
  EXPECT_EQ(second.color[2], 0);
  EXPECT_DOUBLE_EQ(second.intrinsics.fy, 31.0);
  EXPECT_TRUE(second.camera_to_table.isApprox(overheadCameraPose(), 1e-12));
}

TEST(FrameImport, TheDepthScaleAndTheFrameRateApply) {
  Export e;
  e.pair("a_Color.png", "a_Depth.png", 8300);  // units of 0.1 mm
  e.pair("b_Color.png", "b_Depth.png", 8310);
  FrameImportOptions o = e.options();
  o.depth_scale = 0.0001;
  o.fps = 10.0;
  ASSERT_EQ(importFrames(e.dir / "src", e.dir / "rec", o).frames, 2);
  const RecordingIndex index = readRecording(e.dir / "rec");
  EXPECT_NEAR(index.frames[1].t, 0.1, 1e-6);
  EXPECT_EQ(readFrame(index.folderOf(0)).depth_mm[0], 830);
}

TEST(FrameImport, UnpairedFilesAreLeftOutWithAWarning) {
  Export e;
  e.pair("a_Color_1.png", "a_Depth_1.png", 830);
  e.pair("b_Color_2.png", "b_Depth_2.png", 830);
  fs::remove(e.dir / "src" / "b_Depth_2.png");
  const FrameImportResult r = importFrames(e.dir / "src", e.dir / "rec", e.options());
  EXPECT_EQ(r.frames, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("2 colour and 1 depth files"));
}

TEST(FrameImport, BadExportsAreRefusedByName) {
  Export e;
  EXPECT_THAT(e.refusal(e.options()),
              HasSubstr("no pairs of *_Color*.png and *_Depth*.png files (0 colour, 0 depth)"));
  e.pair("a_Color.png", "a_Depth.png", 830);
  std::ofstream(e.dir / "bad.json")
      << R"({"width": 32, "height": 24, "ppx": 15.5, "fx": 30, "fy": 31})";
  FrameImportOptions o = e.options();
  o.intrinsics = e.dir / "bad.json";
  EXPECT_THAT(e.refusal(o), HasSubstr("bad.json: ppy: missing or not a number"));
  std::ofstream(e.dir / "small.json")
      << R"({"width": 64, "height": 48, "ppx": 31.5, "ppy": 23.5, "fx": 60, "fy": 60})";
  o.intrinsics = e.dir / "small.json";
  EXPECT_THAT(e.refusal(o), HasSubstr("small.json: intrinsics of 64x48, but a_Color.png is 32x24"));
  // A colourised depth image (8-bit RGB) has lost its values.
  fs::remove(e.dir / "src" / "a_Depth.png");
  writeColourPng(e.dir / "src" / "a_Depth.png", 32, 24, std::vector<std::uint8_t>(32 * 24 * 3, 90));
  EXPECT_THAT(e.refusal(e.options()),
              HasSubstr("a_Depth.png: depth must be a 16-bit single-channel PNG"));
}

}  // namespace
}  // namespace busboy
