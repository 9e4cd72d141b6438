// The run recorder: each decision's frame on disk (whole, renamed into place) with its row, the
// actions linked to the frame they were decided on and their start in run time, the operator's
// and the devices' events; the frame store's folders and their removal.
#include "run_recorder.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/temp_dir.h"
#include "frame_store.h"
#include "perception/detection_file.h"
#include "perception/rgbd_frame.h"
#include "run_log.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::shared_ptr<const RgbdFrame> smallFrame(std::uint8_t shade) {
  auto f = std::make_shared<RgbdFrame>();
  f->intrinsics = CameraIntrinsics{64, 48, 60.0, 60.0, 31.5, 23.5};
  f->camera_to_table = overheadCameraPose();
  f->color.assign(64 * 48 * 3, shade);
  f->depth_mm.assign(64 * 48, 830);
  return f;
}

Sighting sightingOf(const TableState& table, std::uint8_t shade) {
  Sighting s;
  s.table = table;
  s.frame = smallFrame(shade);
  auto d = std::make_shared<Detection>();
  d->state = table;
  for (const Item& it : table.allItems())
    d->items.push_back(DetectedItem{it, 0.9, 0.8, 0.045, 0.0, std::nullopt});
  s.detection = d;
  return s;
}

ActionRecord recordOf(int index, const std::string& target, double seconds) {
  ActionRecord r;
  r.index = index;
  r.decision = Decision{Grasp{{target}, GraspPose{}}, "nearest", nullptr};
  r.measured_s = seconds;
  return r;
}

TEST(RunRecorder, FramesActionsAndEventsAreLoggedAsTheRunGoes) {
  const TempDir dir;
  const fs::path file = dir.path() / "runs.sqlite";
  RunLog log(file);
  FrameStore store(file);
  const std::int64_t id = log.beginRun(RunStart{});
  std::vector<std::string> errors;
  RunRecorder recorder(log, id, &store, nullptr,
                       [&](const std::string& e) { errors.push_back(e); });
  const TableState scene = generateScene(Tier::One, 2);
  const std::string first = scene.stack(0).bottom().id;

  recorder.perceived(sightingOf(scene, 40));
  recorder.decided(recordOf(0, first, 0).decision, std::nullopt);
  recorder.skipped(SkippedAction{0, recordOf(0, first, 0).decision});
  recorder.actionEnded(recordOf(0, first, 20.0), RunMetrics{});
  recorder.transitioned(RunTransition{RunState::Executing, RunState::Paused, {}, "pause"});
  recorder.transitioned(RunTransition{RunState::Paused, RunState::Perceiving, {}, "resume"});
  recorder.perceived(sightingOf(scene, 90));
  recorder.actionEnded(recordOf(1, first, 15.0), RunMetrics{});
  recorder.transitioned(
      RunTransition{RunState::Executing, RunState::Faulted, {}, "arm: protective stop"});
  recorder.transitioned(RunTransition{RunState::Faulted, RunState::Paused, {}, "acknowledged"});
  recorder.transitioned(RunTransition{RunState::Paused, RunState::Aborted, {}, "operator"});
  recorder.finish();
  EXPECT_TRUE(errors.empty()) << errors.front();

  const std::vector<LoggedFrame> frames = log.frames(id);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(recorder.framesRecorded(), 2);
  for (const LoggedFrame& f : frames) {
    EXPECT_GT(f.bytes, 0);
    const RgbdFrame back = readFrame(FrameStore::locate(file, f.folder));
    EXPECT_EQ(back.intrinsics.width, 64);
    EXPECT_EQ(detectionFromText(f.detections, "row").items.size(), scene.itemCount());
    EXPECT_EQ(f.camera["width"], 64);
  }
  EXPECT_EQ(readFrame(FrameStore::locate(file, frames[1].folder)).color[0], 90);
  EXPECT_FALSE(fs::exists(FrameStore::locate(file, frames[0].folder + ".partial")));

  const std::vector<LoggedAction> actions = log.actions(id);
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].decided_by, "skipped");
  EXPECT_EQ(actions[0].frame, 0);
  EXPECT_EQ(actions[1].frame, 0);
  EXPECT_EQ(actions[1].started_s, 0.0);
  EXPECT_EQ(actions[2].frame, 1);
  EXPECT_EQ(actions[2].started_s, 20.0);

  std::vector<std::string> kinds;
  for (const LoggedEvent& e : log.events(id)) kinds.push_back(e.kind);
  EXPECT_EQ(kinds,
            (std::vector<std::string>{"skip", "pause", "resume", "fault", "acknowledge", "abort"}));
  EXPECT_THAT(log.events(id)[3].text, ::testing::HasSubstr("arm: protective stop"));

  FrameStore::removeRun(file, id);
  EXPECT_FALSE(fs::exists(FrameStore::locate(file, frames[0].folder)));
}

TEST(RunRecorder, AFrameThatCannotBeWrittenIsReportedAndTheRunGoesOn) {
  const TempDir dir;
  const fs::path file = dir.path() / "runs.sqlite";
  RunLog log(file);
  {
    // A file where the frames' folder should be: nothing can be written under it.
    std::ofstream(frameRoot(file)) << "in the way";
  }
  FrameStore store(file);
  const std::int64_t id = log.beginRun(RunStart{});
  std::vector<std::string> errors;
  RunRecorder recorder(log, id, &store, nullptr,
                       [&](const std::string& e) { errors.push_back(e); });
  recorder.perceived(sightingOf(generateScene(Tier::Cups0, 1), 10));
  recorder.actionEnded(recordOf(0, "cup-1", 5.0), RunMetrics{});
  recorder.finish();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0], ::testing::HasSubstr("frame 0"));
  EXPECT_EQ(log.actions(id).size(), 1u);
  EXPECT_EQ(log.frames(id).at(0).bytes, 0);
}

}  // namespace
}  // namespace busboy
