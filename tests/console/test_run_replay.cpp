// The replay's logic, without a widget: each step's action, frame and table from the log, what
// the docks say (every button off, the banner naming the run), what a step cannot show and why,
// and the comparison of a recorded detection with the current detector's.
#include "run_replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/temp_dir.h"
#include "model/scene_file.h"
#include "perception/detection_file.h"
#include "run_log.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

struct Logged {
  explicit Logged(const std::filesystem::path& file) : log(file) {}
  RunLog log;
  std::int64_t id = 0;
};

// A run of two actions, the first decided on frame 0 (whose images are not on disk), the second
// logged as an older busboy would, without geometry or frame.
void writeRun(Logged& l, const TableState& scene) {
  RunStart start;
  start.policy = "stack";
  start.table_label = "Tier 1, seed 4";
  l.id = l.log.beginRun(start);
  Detection seen;
  seen.state = scene;
  LoggedFrame f;
  f.seq = 0;
  f.folder = "runs.frames/run-000001/frame-000";
  f.detections = detectionToText(seen);
  f.perceived = serializeScene(scene);
  l.log.recordFrame(l.id, f);
  ActionRecord r;
  r.decision = Decision{Grasp{{scene.stack(0).bottom().id}, GraspPose{{0.1, 0.0, 0.08}, 0.5}},
                        "nearest first", nullptr};
  r.predicted_s = 11.0;
  r.measured_s = 12.0;
  r.how = DecidedBy::Approved;
  r.effects.binned = {scene.stack(0).bottom().id};
  l.log.recordAction(l.id, r, 0, JointVector{0, -1, 1, -1.5, -1.57, 0}, 0.0);
  l.log.recordSkip(l.id, SkippedAction{1, r.decision});
  RunMetrics m;
  m.actions = 1;
  m.trips = 1;
  m.binned = 1;
  m.opt = 1.0;
  m.time_s = 12.0;
  l.log.endRun(l.id, RunState::Aborted, m);
}

TEST(RunReplay, EachStepHasItsActionTableAndFrameAndSaysWhatItLacks) {
  const test::TempDir dir;
  Logged l(dir.path() / "runs.sqlite");
  const TableState scene = generateScene(Tier::One, 4);
  writeRun(l, scene);
  const ReplayRecord record = loadReplay(l.log.database(), l.id);
  ASSERT_EQ(record.actions.size(), 2u);

  const ReplayStep first = replayStep(record, 0);
  EXPECT_EQ(first.number, 1);
  ASSERT_TRUE(first.action.has_value());
  EXPECT_EQ(std::get<Grasp>(*first.action).targets.front(), scene.stack(0).bottom().id);
  ASSERT_TRUE(first.perceived.has_value());
  EXPECT_TRUE(*first.perceived == scene);
  ASSERT_TRUE(first.detection);
  EXPECT_EQ(first.detection->state.itemCount(), scene.itemCount());
  ASSERT_TRUE(first.arm_q.has_value());
  EXPECT_TRUE(first.frame_folder.empty());  // the images are not on disk
  ASSERT_EQ(first.problems.size(), 1u);
  EXPECT_THAT(first.problems[0], HasSubstr("the frame's images are missing"));

  const ReplayStep skipped = replayStep(record, 1);
  EXPECT_TRUE(skipped.action.has_value());
  EXPECT_EQ(skipped.logged->decided_by, "skipped");

  const RunPresentation p = presentReplay(record, 0);
  EXPECT_FALSE(p.buttons.start || p.buttons.next || p.buttons.approve || p.buttons.skip ||
               p.buttons.pause_resume || p.buttons.abort || p.buttons.acknowledge);
  ASSERT_TRUE(p.banner.has_value());
  EXPECT_THAT(*p.banner, HasSubstr("Replaying run 1 (stack, Tier 1, seed 4"));
  EXPECT_THAT(*p.banner, HasSubstr("nothing is sent to any device"));
  EXPECT_EQ(p.state_line, "Replay of run 1: action 1 of 2");
  EXPECT_EQ(p.offered_title, "Replayed decision 1");
  EXPECT_EQ(p.reason, "nearest first");
  EXPECT_THAT(p.predicted, HasSubstr("predicted 11.0 s, succeeded (approved), took 12.0 s; "));
  EXPECT_THAT(p.predicted, HasSubstr("binned"));
  ASSERT_EQ(p.timeline.size(), 2u);
  EXPECT_EQ(p.timeline[1].decided_by, "skipped");
  EXPECT_EQ(p.figures.binned, 1);
  EXPECT_THAT(presentReplay(record, 1).predicted, HasSubstr("skipped by the operator"));
}

TEST(RunReplay, ARunThatIsNotThereOrHasNoActionsIsRefusedByName) {
  const test::TempDir dir;
  Logged l(dir.path() / "runs.sqlite");
  const std::int64_t empty = l.log.beginRun(RunStart{});
  try {
    loadReplay(l.log.database(), 42);
    FAIL();
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr("there is no run 42"));
  }
  try {
    loadReplay(l.log.database(), empty);
    FAIL();
  } catch (const RunLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no actions to replay"));
  }
}

TEST(RunReplay, DetectionsAreComparedItemByItem) {
  Detection recorded;
  recorded.state = generateScene(Tier::One, 4);
  EXPECT_THAT(compareDetections(recorded, recorded).back(), "no differences");
  Detection fewer = recorded;
  const std::string lost = fewer.state.stack(0).top().id;
  fewer.state.takeFrom(ItemLocation{0, fewer.state.stack(0).size() - 1});
  const std::vector<std::string> lines = compareDetections(recorded, fewer);
  EXPECT_THAT(lines[0], HasSubstr("current detector: 11 items, recorded: 12; 11 found again"));
  EXPECT_THAT(lines.back(), HasSubstr("differs: "));
}

}  // namespace
}  // namespace busboy
