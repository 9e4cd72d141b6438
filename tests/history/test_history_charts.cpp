// The History dock's chart numbers from a literal database: time and OpT per policy and tier
// (count, mean, sample standard deviation, min, max), the runs over the days with their ids and
// each day's means per policy, thinning for drawing, and the point a hover names.
#include "history_charts.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../support/temp_dir.h"
#include "history_filter.h"
#include "literal_database.h"
#include "run_history.h"

namespace busboy {
namespace {

using test::LiteralDatabase;
using test::RunRow;
using test::TempDir;
using ::testing::DoubleNear;
using ::testing::ElementsAre;

RunRow run(const std::string& policy, std::optional<int> tier, double time_s, double opt,
           const std::string& started) {
  RunRow r;
  r.policy = policy;
  r.tier = tier;
  r.time_s = time_s;
  r.opt = opt;
  r.started_at = started;
  return r;
}

class HistoryChartsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    LiteralDatabase db(dir_.path() / "runs.sqlite");
    // Tier 2 (4), random: times 100, 110, 120; OpT 1, 1, 1.3.
    ids_.push_back(db.addRun(run("random", 4, 100.0, 1.0, "2024-05-01T09:00:00Z")));
    ids_.push_back(db.addRun(run("random", 4, 110.0, 1.0, "2024-05-01T15:00:00Z")));
    ids_.push_back(db.addRun(run("random", 4, 120.0, 1.3, "2024-05-02T08:00:00Z")));
    // Tier 2, consolidate: 60, 80; OpT 2, 3.
    ids_.push_back(db.addRun(run("consolidate", 4, 60.0, 2.0, "2024-05-01T10:00:00Z")));
    ids_.push_back(db.addRun(run("consolidate", 4, 80.0, 3.0, "2024-05-02T10:00:00Z")));
    // Tier 1 (3), consolidate: one run.
    ids_.push_back(db.addRun(run("consolidate", 3, 40.0, 2.5, "2024-05-02T11:00:00Z")));
    // No tier (a scene file), random.
    ids_.push_back(db.addRun(run("random", std::nullopt, 30.0, 1.0, "2024-05-03T11:00:00Z")));
    // Without figures: still running, and interrupted.
    RunRow going = run("random", 4, 0.0, 0.0, "2024-05-03T12:00:00Z");
    going.status = "running";
    going.time_s = std::nullopt;
    going.opt = std::nullopt;
    ids_.push_back(db.addRun(going));
    going.status = "interrupted";
    ids_.push_back(db.addRun(going));
    runs_ = RunHistory(dir_.path() / "runs.sqlite").readRuns();
  }

  HistoryCharts charts(const HistoryFilter& filter = {}) const {
    return chartData(runs_, applyFilter(runs_, filter));
  }

  TempDir dir_;
  std::vector<std::int64_t> ids_;
  std::vector<RunSummary> runs_;
};

TEST_F(HistoryChartsTest, PerPolicyAndTierMeanWithSpread) {
  const HistoryCharts c = charts();
  EXPECT_EQ(c.charted, 7);
  EXPECT_EQ(c.without_figures, 2);
  EXPECT_THAT(c.per_policy.groups, ElementsAre("Tier 1", "Tier 2", "no tier"));
  EXPECT_THAT(c.per_policy.policies, ElementsAre("consolidate", "random"));
  ASSERT_EQ(c.per_policy.cells.size(), 4u);  // Tier 1 has no random run, no tier no consolidate

  const PolicySpread* random2 = c.per_policy.find("Tier 2", "random");
  ASSERT_NE(random2, nullptr);
  EXPECT_EQ(random2->time_s.count, 3);
  EXPECT_DOUBLE_EQ(random2->time_s.mean, 110.0);
  EXPECT_DOUBLE_EQ(random2->time_s.stddev, 10.0);  // sample standard deviation of 100, 110, 120
  EXPECT_DOUBLE_EQ(random2->time_s.min, 100.0);
  EXPECT_DOUBLE_EQ(random2->time_s.max, 120.0);
  EXPECT_DOUBLE_EQ(random2->opt.mean, 1.1);
  EXPECT_THAT(random2->opt.stddev, DoubleNear(std::sqrt(0.03), 1e-12));
  EXPECT_DOUBLE_EQ(random2->opt.max, 1.3);

  const PolicySpread* consolidate2 = c.per_policy.find("Tier 2", "consolidate");
  ASSERT_NE(consolidate2, nullptr);
  EXPECT_DOUBLE_EQ(consolidate2->time_s.mean, 70.0);
  EXPECT_DOUBLE_EQ(consolidate2->time_s.stddev, std::sqrt(200.0));
  EXPECT_DOUBLE_EQ(consolidate2->opt.mean, 2.5);

  const PolicySpread* consolidate1 = c.per_policy.find("Tier 1", "consolidate");
  ASSERT_NE(consolidate1, nullptr);
  EXPECT_EQ(consolidate1->time_s.count, 1);
  EXPECT_DOUBLE_EQ(consolidate1->time_s.stddev, 0.0);
  EXPECT_DOUBLE_EQ(consolidate1->time_s.min, 40.0);
  EXPECT_DOUBLE_EQ(consolidate1->time_s.max, 40.0);
  EXPECT_EQ(c.per_policy.find("Tier 1", "random"), nullptr);
  ASSERT_NE(c.per_policy.find("no tier", "random"), nullptr);
  EXPECT_DOUBLE_EQ(c.per_policy.find("no tier", "random")->time_s.mean, 30.0);
}

TEST_F(HistoryChartsTest, OverTheDaysEveryRunWithItsIdAndEachDaysMeanPerPolicy) {
  const HistoryCharts c = charts();
  ASSERT_EQ(c.over_days.size(), 2u);
  const PolicyDays& consolidate = c.over_days[0];
  const PolicyDays& random = c.over_days[1];
  EXPECT_EQ(consolidate.policy, "consolidate");
  EXPECT_EQ(random.policy, "random");

  ASSERT_EQ(random.runs.size(), 4u);  // by start time
  EXPECT_EQ(random.runs[0].run, ids_[0]);
  EXPECT_EQ(random.runs[0].started_ms, *parseIsoUtcMs("2024-05-01T09:00:00Z"));
  EXPECT_EQ(random.runs[0].time_s, 100.0);
  EXPECT_EQ(random.runs[3].run, ids_[6]);
  EXPECT_EQ(random.runs[3].opt, 1.0);

  ASSERT_EQ(random.days.size(), 3u);
  EXPECT_EQ(random.days[0].day, *parseIsoDay("2024-05-01"));
  EXPECT_EQ(random.days[0].noon_ms, *parseIsoUtcMs("2024-05-01T12:00:00Z"));
  EXPECT_EQ(random.days[0].count, 2);
  EXPECT_DOUBLE_EQ(random.days[0].time_s, 105.0);
  EXPECT_DOUBLE_EQ(random.days[0].opt, 1.0);
  EXPECT_EQ(random.days[1].count, 1);
  EXPECT_DOUBLE_EQ(random.days[1].time_s, 120.0);
  EXPECT_DOUBLE_EQ(random.days[1].opt, 1.3);
  EXPECT_EQ(random.days[2].day, *parseIsoDay("2024-05-03"));

  ASSERT_EQ(consolidate.days.size(), 2u);
  EXPECT_EQ(consolidate.days[1].count, 2);  // Tier 2 and Tier 1 on 2024-05-02
  EXPECT_DOUBLE_EQ(consolidate.days[1].time_s, 60.0);
  EXPECT_DOUBLE_EQ(consolidate.days[1].opt, 2.75);
}

TEST_F(HistoryChartsTest, TheChartsFollowTheFilter) {
  HistoryFilter f;
  f.tier = 4;
  const HistoryCharts c = charts(f);
  EXPECT_EQ(c.charted, 5);
  EXPECT_EQ(c.without_figures, 2);
  EXPECT_THAT(c.per_policy.groups, ElementsAre("Tier 2"));
  f.policy = "consolidate";
  const HistoryCharts only = charts(f);
  ASSERT_EQ(only.over_days.size(), 1u);
  EXPECT_EQ(only.over_days[0].runs.size(), 2u);
  EXPECT_EQ(only.per_policy.cells.size(), 1u);
  f.policy = "nobody";
  EXPECT_EQ(charts(f).charted, 0);
  EXPECT_TRUE(charts(f).over_days.empty());
}

TEST(HistoryChartsThinning, SmallSetsAreDrawnWholeLargeOnesKeepEachSlicesExtremes) {
  std::vector<RunPoint> points;
  for (int i = 0; i < 10; ++i) points.push_back(RunPoint{i + 1, i * 1000, 10.0 + i % 3, 1.0});
  EXPECT_EQ(thinForDrawing(points, ChartMetric::Time, 5).size(), 10u);
  // 1,000 runs over 10 s, 10 slices: each slice's lowest and highest time.
  points.clear();
  for (int i = 0; i < 1000; ++i) points.push_back(RunPoint{i, i * 10, 50.0 + (i * 37) % 100, 1.0});
  points[500].time_s = 1000.0;  // an outlier is always drawn
  const std::vector<std::size_t> keep = thinForDrawing(points, ChartMetric::Time, 10);
  EXPECT_EQ(keep.size(), 20u);
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_NE(std::find(keep.begin(), keep.end(), 500u), keep.end());
  double lowest = 1e9;
  for (const std::size_t k : keep) lowest = std::min(lowest, points[k].time_s);
  EXPECT_EQ(lowest, 50.0);
}

TEST(HistoryChartsHover, TheNearestDrawnPointWithinReachIsNamed) {
  const std::vector<RunPoint> points = {
      {7, 0, 10.0, 1.0}, {8, 1000, 20.0, 2.0}, {9, 2000, 30.0, 3.0}};
  const std::vector<std::size_t> drawn = {0, 2};
  // 10 ms and 0.1 s per pixel: (990 ms, 20 s) is 1 px from run 8, but run 8 is not drawn.
  EXPECT_FALSE(nearestPoint(points, drawn, ChartMetric::Time, 990, 20.0, 10.0, 0.1, 8.0));
  EXPECT_EQ(nearestPoint(points, {0, 1, 2}, ChartMetric::Time, 990, 20.0, 10.0, 0.1, 8.0), 1u);
  EXPECT_EQ(nearestPoint(points, drawn, ChartMetric::OpT, 1990, 2.95, 10.0, 0.01, 8.0), 2u);
}

TEST(HistoryChartsDayAxis, WholeDaysWithTicksAtMidnights) {
  const DayAxis one = dayAxis(100, 100, 6);  // one day: its midnight to the next
  EXPECT_EQ(one.first_day, 100);
  EXPECT_EQ(one.end_day, 101);
  EXPECT_EQ(one.tick_count, 2);
  const DayAxis four = dayAxis(100, 103, 6);  // a tick every day
  EXPECT_EQ(four.end_day, 104);
  EXPECT_EQ(four.tick_count, 5);
  const DayAxis sixty = dayAxis(0, 59, 6);  // 60 days: a tick every 12 days
  EXPECT_EQ(sixty.end_day, 60);
  EXPECT_EQ(sixty.tick_count, 6);
  const DayAxis eleven = dayAxis(0, 10, 6);  // 11 days: every 3 days, to day 12
  EXPECT_EQ(eleven.end_day, 12);
  EXPECT_EQ(eleven.tick_count, 5);
}

}  // namespace
}  // namespace busboy
