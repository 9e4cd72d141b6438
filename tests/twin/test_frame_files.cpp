// Frame folders: writeFrame then readFrame gives back the colour, depth, intrinsics, camera pose
// and true scene, for a synthetic frame and a captured one; broken folders are FrameErrors that
// say which file is wrong and how.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/tiers.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A small frame whose every byte differs from its neighbours', depth over the whole 16-bit range.
RgbdFrame syntheticFrame(int width = 32, int height = 24) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics{width, height, 40.25, 41.5, 15.75, 11.125};
  Eigen::Isometry3d pose = overheadCameraPose(defaultCell());
  pose.linear() =
      pose.linear() *
      Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.translation() += Eigen::Vector3d(0.012, -0.034, 0.005);
  f.camera_to_table = pose;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  f.color.resize(3 * n);
  for (std::size_t i = 0; i < f.color.size(); ++i)
    f.color[i] = static_cast<std::uint8_t>((i * 37 + 11) % 256);
  f.depth_mm.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    f.depth_mm[i] = static_cast<std::uint16_t>((i * 2039 + 830) % 65536);
  f.depth_mm[0] = 0;
  f.depth_mm[1] = 65535;
  return f;
}

void expectSameFrame(const RgbdFrame& a, const RgbdFrame& b) {
  EXPECT_EQ(a.intrinsics, b.intrinsics);
  EXPECT_TRUE(a.camera_to_table.matrix().isApprox(b.camera_to_table.matrix(), 1e-12))
      << a.camera_to_table.matrix() << "\nvs\n"
      << b.camera_to_table.matrix();
  EXPECT_TRUE(a.color == b.color) << "colour differs";
  EXPECT_TRUE(a.depth_mm == b.depth_mm) << "depth differs";
}

TEST(FrameFiles, ASyntheticFrameRoundTrips) {
  const test::TempDir dir;
  const RgbdFrame f = syntheticFrame();
  const TableState truth = generateScene(Tier::Two, 3);
  writeFrame(dir.path() / "frame", f, &truth);
  for (const char* name : {"color.png", "depth.png", "camera.json", "scene.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "frame" / name)) << name;
  }
  expectSameFrame(f, readFrame(dir.path() / "frame"));
  const std::optional<TableState> back = readFrameTruth(dir.path() / "frame");
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(*back == truth) << "scene.json differs";
}

TEST(FrameFiles, AFrameWithoutTruthReadsBackWithout) {
  const test::TempDir dir;
  const RgbdFrame f = syntheticFrame();
  writeFrame(dir.path(), f);
  EXPECT_FALSE(fs::exists(dir.path() / "scene.json"));
  const RgbdFrame back = readFrame(dir.path());
  EXPECT_FALSE(readFrameTruth(dir.path()).has_value());
  expectSameFrame(f, back);
}

TEST(FrameFiles, WritingImagesThatDoNotMatchTheIntrinsicsIsAnError) {
  const test::TempDir dir;
  RgbdFrame f = syntheticFrame();
  f.depth_mm.pop_back();
  try {
    writeFrame(dir.path() / "frame", f);
    FAIL() << "no exception";
  } catch (const FrameError& e) {
    EXPECT_THAT(e.what(), HasSubstr("32 x 24"));
  }
}

TEST(FrameFiles, AFolderThatCannotBeMadeIsAnError) {
  const test::TempDir dir;
  std::ofstream(dir.path() / "plain_file") << "not a folder";
  try {
    writeFrame(dir.path() / "plain_file" / "frame", syntheticFrame());
    FAIL() << "no exception";
  } catch (const FrameError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir.path() / "plain_file" / "frame").string()));
    EXPECT_THAT(e.what(), HasSubstr("cannot create the folder"));
  }
}

class CapturedFrame : public test::TwinTest {};

TEST_F(CapturedFrame, ACapturedFrameRoundTripsWithItsTruth) {
  const test::TempDir dir;
  camera().setNoise(CameraNoise{});
  const TableState state = generateScene(Tier::Two, 3);
  const RgbdFrame f = shoot(state, 9);
  writeFrame(dir.path(), f, &state);
  expectSameFrame(f, readFrame(dir.path()));
  EXPECT_TRUE(*readFrameTruth(dir.path()) == state);
  EXPECT_EQ(readFrame(dir.path()).intrinsics, CameraIntrinsics{});
}

// Broken folders, each made from a good one.
class BadFrame : public ::testing::Test {
 protected:
  void SetUp() override { writeFrame(folder(), syntheticFrame()); }
  fs::path folder() const { return dir_.path() / "frame"; }
  std::string readError() const {
    try {
      (void)readFrame(folder());
    } catch (const FrameError& e) {
      return e.what();
    }
    ADD_FAILURE() << "readFrame did not throw";
    return "";
  }
  void editCamera(const std::function<void(nlohmann::json&)>& edit) const {
    nlohmann::json cam;
    std::ifstream(folder() / "camera.json") >> cam;
    edit(cam);
    std::ofstream(folder() / "camera.json") << cam.dump();
  }
  test::TempDir dir_;
};

TEST_F(BadFrame, AMissingFolder) {
  fs::remove_all(folder());
  EXPECT_THAT(readError(), HasSubstr((folder() / "camera.json").string() + ": cannot open"));
}

TEST_F(BadFrame, AMissingCameraJson) {
  fs::remove(folder() / "camera.json");
  EXPECT_THAT(readError(), HasSubstr("camera.json: cannot open"));
}

TEST_F(BadFrame, AMalformedCameraJson) {
  std::ofstream(folder() / "camera.json") << "{\"width\": 32, \"height\": ";
  const std::string error = readError();
  EXPECT_THAT(error, HasSubstr("camera.json"));
  EXPECT_THAT(error, HasSubstr("malformed JSON"));
}

TEST_F(BadFrame, ACameraJsonWithoutFx) {
  editCamera([](nlohmann::json& cam) { cam.erase("fx"); });
  const std::string error = readError();
  EXPECT_THAT(error, HasSubstr("camera.json"));
  EXPECT_THAT(error, HasSubstr("fx"));
}

// Found by tests/fuzz/fuzz_frame_folder: a width too large for an integer, which JSON holds as a
// double, went through get<int> (undefined behaviour: UndefinedBehaviorSanitizer's
// float-cast-overflow). The fuzzer's camera.json, with the start of a PNG it ran into after it.
TEST_F(BadFrame, AWidthThatIsNoWholeNumberOfPixels) {
  const std::string json = R"({
  "camera_to_table": [
    [
      1.0,
      0.0,
      0.0,
      0.0
    ],
    [
      0.0,
      -1.0,
      0.0,
        0.0,
      0.0,
      0.0,
      1.0
    ]
  ],
  "cx": 3.5,
  "cy": 2.5,
  "depth_unit": "mm",
  "format": "busboy-camera",
  "fx": 7.5,
  "fy": 7.5,
  "height": 6,
  "version": 1,
  "width": 888888888888888888888888
}
)";
  const std::string after(
      "\x6a\x00\x00\x00\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52"
      "\x00\x00\x00\x08\x00\x00\x00\x06\x08\x02\x00\x00\x00\x71\x67\x48\xac\x00\x00\x00"
      "\x31\x49\x44\x41\x54\x08\x1d\x1d\x63\xe4\xe2\x17\xe1\xc7\x06\x18",
      56);
  std::ofstream(folder() / "camera.json", std::ios::binary) << json + after;
  EXPECT_THAT(
      readError(),
      HasSubstr("camera.json: width: 8.888888888888889e+23 is not a whole number of pixels"));
  editCamera([](nlohmann::json& cam) {
    cam["width"] = 32;
    cam["height"] = 24.5;
  });
  EXPECT_THAT(readError(), HasSubstr("camera.json: height: 24.5 is not a whole number of pixels"));
}

TEST_F(BadFrame, ANonPositiveFocalLength) {
  editCamera([](nlohmann::json& cam) { cam["fy"] = -41.5; });
  EXPECT_THAT(readError(), HasSubstr("camera.json: width, height, fx and fy must be positive"));
}

TEST_F(BadFrame, AMissingDepthPng) {
  fs::remove(folder() / "depth.png");
  EXPECT_THAT(readError(),
              HasSubstr((folder() / "depth.png").string() + ": missing or unreadable"));
}

TEST_F(BadFrame, AMissingColorPng) {
  fs::remove(folder() / "color.png");
  EXPECT_THAT(readError(), HasSubstr("color.png: missing or unreadable"));
}

TEST_F(BadFrame, AnEightBitColourDepth) {
  fs::copy_file(folder() / "color.png", folder() / "depth.png",
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(readError(), HasSubstr("depth.png: expected 16-bit single-channel depth"));
}

TEST_F(BadFrame, IntrinsicsThatDoNotMatchTheImages) {
  editCamera([](nlohmann::json& cam) { cam["width"] = 40; });
  EXPECT_THAT(readError(), HasSubstr("color.png: 32 x 24 does not match camera.json's 40 x 24"));
}

TEST_F(BadFrame, ADepthImageOfAnotherSize) {
  const fs::path other = dir_.path() / "other";
  writeFrame(other, syntheticFrame(32, 20));
  fs::copy_file(other / "depth.png", folder() / "depth.png", fs::copy_options::overwrite_existing);
  EXPECT_THAT(readError(), HasSubstr("depth.png: 32 x 20 does not match camera.json's 32 x 24"));
}

// Found looking into tests/fuzz/fuzz_frame_folder's reach: a 174-byte color.png whose header
// declares 32000 x 32000 pixels (one row of data) made readFrame decode it into 3 GB.
TEST_F(BadFrame, AColourPngDeclaringAHugeImageIsRefusedBeforeDecoding) {
  const std::string png(
      "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x7d\x00\x00\x00\x7d\x00"
      "\x08\x02\x00\x00\x00\x0c\xe0\x45\x5a\x00\x00\x00\x75\x49\x44\x41\x54\x78\xda\xed\xc1\x81\x00\x00"
      "\x00\x00\x02\xa0\x11\xf6\xa7\x9d\x60\x83\x2a\x05\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x38\x06\xbc\xcb\x71\x5a\x45\xd7\x33\x2f\x00\x00\x00\x00\x49\x45"
      "\x4e\x44\xae\x42\x60\x82",
      174);
  std::ofstream(folder() / "color.png", std::ios::binary) << png;
  EXPECT_THAT(readError(),
              HasSubstr("color.png: 32000 x 32000 does not match camera.json's 32 x 24"));
  editCamera([](nlohmann::json& cam) {
    cam["width"] = 32000;
    cam["height"] = 32000;
  });
  EXPECT_THAT(
      readError(),
      HasSubstr("camera.json: 32000 x 32000 is more than the 4096 x 4096 pixels busboy reads"));
}

TEST_F(BadFrame, AllZeroDepth) {
  RgbdFrame f = syntheticFrame();
  std::fill(f.depth_mm.begin(), f.depth_mm.end(), std::uint16_t{0});
  writeFrame(folder(), f);
  EXPECT_THAT(readError(), HasSubstr("depth.png: no depth reading at all"));
}

}  // namespace
}  // namespace busboy
