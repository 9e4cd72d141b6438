// Recordings: written as a run goes on and read back frame for frame, played by a camera in the
// recorded order, and every bad index refused with the file, the entry and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "perception/rgbd_frame.h"
#include "recording/recorded_camera.h"
#include "recording/recording.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A small frame whose pixels say which it is.
RgbdFrame frameNumber(int n) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics{32, 24, 30.0, 30.0, 15.5, 11.5};
  f.camera_to_table = overheadCameraPose();
  f.color.assign(32 * 24 * 3, static_cast<std::uint8_t>(10 * n));
  f.depth_mm.assign(32 * 24, static_cast<std::uint16_t>(800 + n));
  f.captured_at =
      std::chrono::steady_clock::time_point{} + std::chrono::milliseconds(1000 + 250 * n);
  return f;
}

// A camera that gives numbered frames.
class NumberedCamera final : public Camera {
 public:
  CameraIntrinsics intrinsics() const override { return frameNumber(0).intrinsics; }
  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds) override {
    frame = frameNumber(next_++);
    return DeviceResult::ok();
  }
  DeviceStatus status() const override { return DeviceStatus::Ok; }
  DeviceResult resetFault() override { return DeviceResult::ok(); }

 private:
  int next_ = 0;
};

struct TempDir {
  TempDir()
      : path(fs::temp_directory_path() /
             ("busboy-recording-" + std::to_string(::getpid()) + "-" + std::to_string(counter++))) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
  static inline int counter = 0;
};

std::string refusal(const fs::path& dir) {
  try {
    (void)readRecording(dir);
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

void writeIndex(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / "recording.json") << text;
}

TEST(Recording, ARecordingCameraWritesWhatItGivesAndARecordedCameraPlaysItBack) {
  TempDir dir;
  {
    RecordingCamera recording(std::make_shared<NumberedCamera>(), dir.path / "run");
    for (int i = 0; i < 3; ++i) {
      RgbdFrame f;
      ASSERT_TRUE(recording.capture(f, std::chrono::milliseconds(100)));
      EXPECT_EQ(f.depth_mm[0], 800 + i);
    }
    EXPECT_EQ(recording.recorded(), 3);
  }
  const RecordingIndex index = readRecording(dir.path / "run");
  ASSERT_EQ(index.frames.size(), 3u);
  EXPECT_EQ(index.frames[1].folder, "frame-000001");
  EXPECT_DOUBLE_EQ(index.frames[0].t, 0.0);
  EXPECT_DOUBLE_EQ(index.frames[2].t, 0.5);  // the capture times, from the first frame

  RecordedCamera playback(dir.path / "run");
  EXPECT_EQ(playback.intrinsics(), frameNumber(0).intrinsics);
  for (int i = 0; i < 3; ++i) {
    RgbdFrame f;
    ASSERT_TRUE(playback.capture(f, std::chrono::milliseconds(100)));
    EXPECT_EQ(f.depth_mm[0], 800 + i);
    EXPECT_EQ(f.color[0], 10 * i);
    EXPECT_TRUE(f.camera_to_table.isApprox(overheadCameraPose(), 1e-12));
  }
  RgbdFrame after;
  const DeviceResult end = playback.capture(after, std::chrono::milliseconds(100));
  EXPECT_EQ(end.status, DeviceStatus::Timeout);
  EXPECT_THAT(end.message, HasSubstr("no more frames (3 played)"));
  EXPECT_EQ(playback.played(), 3);
}

TEST(Recording, ALoopingPlaybackStartsAgain) {
  TempDir dir;
  {
    RecordingWriter w(dir.path);
    w.add(frameNumber(0));
    w.add(frameNumber(1));
  }
  RecordedCamera playback(dir.path, /*loop=*/true);
  RgbdFrame f;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(playback.capture(f, std::chrono::milliseconds(100)));
  EXPECT_EQ(f.depth_mm[0], 800);  // the third capture is the first frame again
}

TEST(Recording, AFrameThatCannotBeReadIsAFaultNamingItAndPlayGoesOn) {
  TempDir dir;
  {
    RecordingWriter w(dir.path);
    for (int i = 0; i < 3; ++i) w.add(frameNumber(i));
  }
  fs::remove(dir.path / "frame-000001" / "depth.png");
  RecordedCamera playback(dir.path);
  RgbdFrame f;
  ASSERT_TRUE(playback.capture(f, std::chrono::milliseconds(100)));
  const DeviceResult bad = playback.capture(f, std::chrono::milliseconds(100));
  EXPECT_EQ(bad.status, DeviceStatus::Fault);
  EXPECT_THAT(bad.message, HasSubstr("recorded frame 1"));
  EXPECT_THAT(bad.message, HasSubstr("depth.png"));
  EXPECT_EQ(playback.status(), DeviceStatus::Fault);
  ASSERT_TRUE(playback.capture(f, std::chrono::milliseconds(100)));
  EXPECT_EQ(f.depth_mm[0], 802);
}

TEST(Recording, AWriterNeverOverwrites) {
  TempDir dir;
  { RecordingWriter w(dir.path); }
  try {
    RecordingWriter again(dir.path);
    ADD_FAILURE() << "nothing thrown";
  } catch (const RecordingError& e) {
    EXPECT_THAT(e.what(), HasSubstr("already holds a recording"));
  }
  TempDir other;
  fs::create_directories(other.path);
  std::ofstream(other.path / "notes.txt") << "mine";
  try {
    RecordingWriter into(other.path);
    ADD_FAILURE() << "nothing thrown";
  } catch (const RecordingError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not empty"));
  }
}

TEST(Recording, ABadIndexIsRefusedWithTheFileTheEntryAndTheField) {
  TempDir dir;
  EXPECT_THAT(refusal(dir.path), HasSubstr("recording.json: cannot open"));
  writeIndex(dir.path, "{ not json");
  EXPECT_THAT(refusal(dir.path), HasSubstr("not JSON"));
  writeIndex(dir.path, R"({"format": "busboy-scene", "version": 1, "frames": []})");
  EXPECT_THAT(refusal(dir.path), HasSubstr("format: not \"busboy-recording\""));
  writeIndex(dir.path, R"({"format": "busboy-recording", "version": 9, "frames": []})");
  EXPECT_THAT(refusal(dir.path), HasSubstr("version 9: this busboy reads version 1 to 1"));
  writeIndex(
      dir.path,
      R"({"format": "busboy-recording", "version": 1, "frames": [{"folder": "frame-000000", "t": 0}]})");
  EXPECT_THAT(refusal(dir.path), HasSubstr("frames[0].folder: 'frame-000000' is missing"));
  writeIndex(
      dir.path,
      R"({"format": "busboy-recording", "version": 1, "frames": [{"folder": "../etc", "t": 0}]})");
  EXPECT_THAT(refusal(dir.path),
              HasSubstr("frames[0].folder: '../etc' is not inside the recording"));
  fs::create_directories(dir.path / "a");
  fs::create_directories(dir.path / "b");
  writeIndex(dir.path, R"({"format": "busboy-recording", "version": 1,
                           "frames": [{"folder": "a", "t": 2.0}, {"folder": "b", "t": 1.0}]})");
  EXPECT_THAT(refusal(dir.path),
              HasSubstr("frames[1].t: 1.000000 is before the frame ahead of it"));
  writeIndex(dir.path,
             R"({"format": "busboy-recording", "version": 1, "frames": [{"folder": "a"}]})");
  EXPECT_THAT(refusal(dir.path), HasSubstr("frames[0].t: missing or not a number"));
  writeIndex(dir.path, R"({"format": "busboy-recording", "version": 1, "frames": []})");
  EXPECT_EQ(readRecording(dir.path).warnings.size(), 1u);
  try {
    RecordedCamera empty(dir.path);
    ADD_FAILURE() << "nothing thrown";
  } catch (const RecordingError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no frames to play"));
  }
}

// Found by tests/fuzz/fuzz_recording_index: a format that is no string (here a number, the JSON
// followed by bytes the reader never gets to) made json::value throw type_error out of
// readRecording.
TEST(Recording, AFormatThatIsNoStringIsRefused) {
  TempDir dir;
  writeIndex(dir.path, "{\n \"format\": 0.0\n} }e-0000{");
  EXPECT_THAT(refusal(dir.path), HasSubstr("recording.json: format: not \"busboy-recording\""));
  writeIndex(dir.path, R"({"format": ["busboy-recording"], "version": 1, "frames": []})");
  EXPECT_THAT(refusal(dir.path), HasSubstr("format: not \"busboy-recording\""));
}

}  // namespace
}  // namespace busboy
