// Reports of the run history, made with no display: Table I over a selection with its ratios,
// the HTML names every run and carries its images inline, the PDF has its pages, one run's
// report shows its timeline, events and the frames of its failures, and a file that cannot be
// written is named.
#include "run_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QGuiApplication>

#include "../support/temp_dir.h"
#include "../support/text_file.h"
#include "frame_store.h"
#include "history_filter.h"
#include "model/camera_frame.h"
#include "report_tables.h"
#include "run_history.h"
#include "run_log.h"
#include "run_recorder.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;
using test::readText;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::int64_t addRun(RunLog& log, const std::string& policy, Tier tier, double time_s, double opt,
                    int failures, RunSource source = RunSource::Live) {
  RunStart s;
  s.policy = policy;
  s.tier = static_cast<int>(tier);
  s.table_label = "Tier " + std::string(toString(tier));
  s.source = source;
  const std::int64_t id = log.beginRun(s);
  RunMetrics m;
  m.time_s = time_s;
  m.opt = opt;
  m.trips = 3;
  m.binned = 12 - failures;
  m.failures = failures;
  m.left_on_table = failures;
  log.endRun(id, RunState::Done, m);
  return id;
}

TEST(RunReport, TableOneHasTheRatiosAgainstRandomOnTheSameTier) {
  std::vector<RunSummary> runs(4);
  const auto set = [](RunSummary& r, const char* policy, int tier, double t, double opt,
                      int failures) {
    r.policy = policy;
    r.tier = tier;
    r.time_s = t;
    r.opt = opt;
    r.failures = failures;
  };
  set(runs[0], "random", 4, 100.0, 1.0, 1);
  set(runs[1], "random", 4, 120.0, 1.0, 0);
  set(runs[2], "consolidate", 4, 55.0, 4.0, 0);
  set(runs[3], "consolidate", 3, 50.0, 3.0, 0);  // Tier 1: no Random to compare with
  const std::vector<TableOneRow> rows = tableOne(runs, {0, 1, 2, 3});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].group, "Tier 1");
  EXPECT_FALSE(rows[0].time_ratio.has_value());
  EXPECT_EQ(rows[1].policy, "random");
  EXPECT_EQ(rows[1].runs, 2);
  EXPECT_DOUBLE_EQ(rows[1].time_s.mean, 110.0);
  EXPECT_EQ(rows[1].failures_total, 1);
  EXPECT_EQ(rows[2].policy, "consolidate");
  EXPECT_DOUBLE_EQ(*rows[2].time_ratio, 2.0);
  EXPECT_DOUBLE_EQ(*rows[2].opt_ratio, 4.0);
  EXPECT_EQ(meanWithSpread(rows[1].time_s, 1), "110.0 ± 14.1");
}

TEST(RunReport, ASelectionAsHtmlNamesEveryRunAndAsPdfHasItsPages) {
  const test::TempDir dir;
  const fs::path db = dir.path() / "runs.sqlite";
  std::vector<std::int64_t> ids;
  {
    RunLog log(db);
    for (int i = 0; i < 6; ++i)
      ids.push_back(addRun(log, "random", Tier::Two, 90.0 + i, 1.2, 0, RunSource::Batch));
    for (int i = 0; i < 6; ++i)
      ids.push_back(addRun(log, "consolidate", Tier::Two, 50.0 + i, 4.0, i == 2 ? 1 : 0));
  }
  const RunHistory history(db);
  const std::vector<RunSummary> runs = history.readRuns();
  const std::vector<std::size_t> shown = applyFilter(runs, HistoryFilter{});
  const Report report = selectionReport(runs, shown, "every run", db);
  EXPECT_EQ(report.images.size(), 4u);
  writeHtml(report, dir.path() / "history.html");
  const std::string html = readText(dir.path() / "history.html");
  for (const std::int64_t id : ids)
    EXPECT_THAT(html, HasSubstr("<td>run " + std::to_string(id) + "</td>"));
  EXPECT_THAT(html, HasSubstr("<th>Time Ratio</th>"));
  EXPECT_THAT(html, HasSubstr("<td>1.76</td>"));  // Random's 92.5 s over consolidate's 52.5 s
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 4);
  EXPECT_THAT(html, Not(HasSubstr("src=\"time-per-policy.png\"")));  // self-contained

  const int pages = writePdf(report, dir.path() / "history.pdf");
  const std::string pdf = readText(dir.path() / "history.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_GE(pages, 2);  // four charts do not fit on one A4 page
  EXPECT_EQ(count(pdf, "/Type /Page") - count(pdf, "/Type /Pages"), pages);
}

TEST(RunReport, OneRunShowsItsTimelineEventsAndTheFramesOfItsFailures) {
  const test::TempDir dir;
  const fs::path db = dir.path() / "runs.sqlite";
  std::int64_t id = 0;
  {
    RunLog log(db);
    FrameStore store(db);
    RunStart s;
    s.policy = "stack";
    s.tier = static_cast<int>(Tier::One);
    s.table_label = "Tier 1, seed 4";
    id = log.beginRun(s);
    RunRecorder recorder(log, id, &store, nullptr, {});
    const TableState scene = generateScene(Tier::One, 4);
    for (int i = 0; i < 3; ++i) {
      Sighting sight;
      sight.table = scene;
      auto frame = std::make_shared<RgbdFrame>();
      frame->intrinsics = CameraIntrinsics{64, 48, 60.0, 60.0, 31.5, 23.5};
      frame->color.assign(std::size_t{64} * 48 * 3, static_cast<std::uint8_t>(60 * i));
      frame->depth_mm.assign(std::size_t{64} * 48, 830);
      sight.frame = frame;
      sight.detection = std::make_shared<Detection>();
      recorder.perceived(sight);
      if (i == 2) break;
      ActionRecord r;
      r.index = i;
      r.decision = Decision{Grasp{{scene.stack(0).bottom().id}, GraspPose{}}, "nearest", nullptr};
      r.measured_s = 10.0;
      if (i == 1) r.effects.dropped = {"cup-3"};
      recorder.actionEnded(r, RunMetrics{});
    }
    recorder.transitioned(
        RunTransition{RunState::Executing, RunState::Faulted, {}, "gripper: fault"});
    recorder.finish();
    RunMetrics m;
    m.time_s = 20.0;
    m.failures = 1;
    log.endRun(id, RunState::Done, m);
  }
  const Report report = runReport(db, id);
  EXPECT_THAT(report.title, HasSubstr("run " + std::to_string(id) + ": stack on Tier 1, seed 4"));
  writeHtml(report, dir.path() / "run.html");
  const std::string html = readText(dir.path() / "run.html");
  EXPECT_THAT(html, HasSubstr("<h3>Action 2: succeeded</h3>"));  // the one that dropped cup-3
  EXPECT_THAT(html, HasSubstr("cup-3 dropped"));
  EXPECT_THAT(html, Not(HasSubstr("<h3>Action 1:")));
  EXPECT_THAT(html, HasSubstr("gripper: fault"));
  // The timeline and the frames before and after the failure.
  EXPECT_EQ(report.images.size(), 3u);
  EXPECT_EQ(report.images[1].name, "action-2-frame-1.png");
  EXPECT_EQ(report.images[2].name, "action-2-frame-2.png");
  EXPECT_GE(writePdf(report, dir.path() / "run.pdf"), 1);
  EXPECT_THROW(runReport(db, id + 10), RunLogError);
}

TEST(RunReport, AFileThatCannotBeWrittenIsNamed) {
  Report r{"t", "<html></html>", {}};
  const fs::path bad = "/nonexistent-folder/report.html";
  try {
    writeHtml(r, bad);
    FAIL();
  } catch (const HistoryError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad.string()));
  }
  EXPECT_EQ(escapeHtml("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

}  // namespace
}  // namespace busboy

// Fonts and painting need a GUI application; the offscreen platform needs no display.
int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
