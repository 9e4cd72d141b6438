// The History dock's filter on a literal database: each choice narrows the runs as it says,
// the choices offered are the values present, and the browser keeps its filter and sort.
#include "history_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/temp_dir.h"
#include "history_browser.h"
#include "literal_database.h"
#include "run_history.h"

namespace busboy {
namespace {

using test::LiteralDatabase;
using test::RunRow;
using test::TempDir;
using ::testing::ElementsAre;

// Six runs that differ in one thing each from a baseline (random, Tier 2, simulated, live, done,
// 2024-05-01).
class HistoryFilterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    LiteralDatabase db(dir_.path() / "runs.sqlite");
    RunRow base;
    ids_.push_back(db.addRun(base));  // 0: the baseline
    RunRow r = base;
    r.policy = "consolidate";
    ids_.push_back(db.addRun(r));  // 1
    r = base;
    r.tier = std::nullopt;
    r.table_label = "Kitchen.json";
    ids_.push_back(db.addRun(r));  // 2
    r = base;
    r.simulated = false;
    r.cell = "UR5 at 10.0.0.2";
    ids_.push_back(db.addRun(r));  // 3
    r = base;
    r.status = "aborted";
    r.started_at = "2024-05-03T23:59:59.999Z";
    ids_.push_back(db.addRun(r));  // 4
    r = base;
    r.source = "batch";
    r.tier = 3;
    r.table_label = "Tier 1, scene 12";
    r.started_at = "2024-04-30T00:00:00.000Z";
    ids_.push_back(db.addRun(r));  // 5
    runs_ = RunHistory(dir_.path() / "runs.sqlite").readRuns();
  }

  // The ids passing `filter`, oldest first.
  std::vector<std::int64_t> pass(const HistoryFilter& filter) const {
    std::vector<std::int64_t> out;
    for (const std::size_t i : applyFilter(runs_, filter)) out.push_back(runs_[i].id);
    std::sort(out.begin(), out.end());
    return out;
  }
  std::int64_t id(std::size_t i) const { return ids_.at(i); }

  TempDir dir_;
  std::vector<std::int64_t> ids_;
  std::vector<RunSummary> runs_;
};

TEST_F(HistoryFilterTest, NoChoiceShowsEveryRun) { EXPECT_EQ(pass(HistoryFilter{}).size(), 6u); }

TEST_F(HistoryFilterTest, EachChoiceNarrowsToItsRuns) {
  HistoryFilter f;
  f.policy = "consolidate";
  EXPECT_THAT(pass(f), ElementsAre(id(1)));
  f = {};
  f.tier = 3;
  EXPECT_THAT(pass(f), ElementsAre(id(5)));
  f.tier = kNoTier;
  EXPECT_THAT(pass(f), ElementsAre(id(2)));
  f = {};
  f.scene = "kitchen";  // ignoring case, anywhere in the label
  EXPECT_THAT(pass(f), ElementsAre(id(2)));
  f.scene = "scene 1";
  EXPECT_THAT(pass(f), ElementsAre(id(5)));
  f = {};
  f.simulated = false;
  EXPECT_THAT(pass(f), ElementsAre(id(3)));
  f.simulated = true;
  EXPECT_EQ(pass(f).size(), 5u);
  f = {};
  f.status = "aborted";
  EXPECT_THAT(pass(f), ElementsAre(id(4)));
  f = {};
  f.source = "batch";
  EXPECT_THAT(pass(f), ElementsAre(id(5)));
  f.source = "live";
  EXPECT_EQ(pass(f).size(), 5u);
}

TEST_F(HistoryFilterTest, TheDateRangeIncludesBothDaysInUtc) {
  HistoryFilter f;
  f.from_day = parseIsoDay("2024-05-01");
  f.to_day = parseIsoDay("2024-05-01");
  EXPECT_THAT(pass(f), ElementsAre(id(0), id(1), id(2), id(3)));
  f.to_day = parseIsoDay("2024-05-03");  // 23:59:59.999 on the last day is in
  EXPECT_EQ(pass(f).size(), 5u);
  f.from_day = std::nullopt;
  f.to_day = parseIsoDay("2024-04-30");
  EXPECT_THAT(pass(f), ElementsAre(id(5)));
  f.from_day = parseIsoDay("2024-05-04");
  f.to_day = std::nullopt;
  EXPECT_TRUE(pass(f).empty());
}

TEST_F(HistoryFilterTest, ChoicesCombine) {
  HistoryFilter f;
  f.policy = "random";
  f.simulated = true;
  f.source = "live";
  f.status = "done";
  f.tier = 4;
  EXPECT_THAT(pass(f), ElementsAre(id(0)));
}

TEST_F(HistoryFilterTest, ChoicesOfferTheValuesPresent) {
  const FilterChoices c = filterChoices(runs_);
  EXPECT_THAT(c.policies, ElementsAre("consolidate", "random"));
  EXPECT_THAT(c.tiers, ElementsAre(3, 4, kNoTier));
  EXPECT_THAT(c.statuses, ElementsAre("aborted", "done"));
  EXPECT_THAT(c.sources, ElementsAre("batch", "live"));
  EXPECT_EQ(c.first_day, parseIsoDay("2024-04-30"));
  EXPECT_EQ(c.last_day, parseIsoDay("2024-05-03"));
}

TEST_F(HistoryFilterTest, TheBrowserKeepsItsFilterAndSortAcrossAReload) {
  HistoryBrowser browser;
  browser.setRuns(runs_);
  EXPECT_EQ(browser.rowCount(), 6u);
  EXPECT_EQ(browser.row(0).id, id(5));  // newest id first
  HistoryFilter f;
  f.policy = "random";
  browser.setFilter(f);
  EXPECT_EQ(browser.rowCount(), 5u);
  browser.sortBy(HistoryColumn::Started, true);
  EXPECT_EQ(browser.row(0).id, id(5));  // 2024-04-30
  EXPECT_EQ(browser.row(4).id, id(4));  // 2024-05-03
  EXPECT_EQ(browser.rowOf(id(4)), 4u);
  EXPECT_FALSE(browser.rowOf(id(1)));  // filtered out
  browser.setRuns(runs_);
  EXPECT_EQ(browser.rowCount(), 5u);
  EXPECT_EQ(browser.row(0).id, id(5));
  EXPECT_EQ(browser.sortColumn(), HistoryColumn::Started);
}

TEST(HistoryColumns, SortByValueWithUnknownFiguresFirst) {
  std::vector<RunSummary> runs(4);
  runs[0].id = 1;
  runs[0].time_s = 10.0;
  runs[1].id = 2;
  runs[1].time_s = 9.5;
  runs[2].id = 3;
  runs[3].id = 4;
  runs[3].time_s = 100.0;
  std::vector<std::size_t> rows = {0, 1, 2, 3};
  sortRows(runs, rows, HistoryColumn::Time, true);
  EXPECT_THAT(rows, ElementsAre(2, 1, 0, 3));
  sortRows(runs, rows, HistoryColumn::Time, false);
  EXPECT_THAT(rows, ElementsAre(3, 0, 1, 2));
  EXPECT_EQ(cellText(runs[2], HistoryColumn::Time), "-");
  EXPECT_EQ(cellText(runs[1], HistoryColumn::Time), "9.5");
}

}  // namespace
}  // namespace busboy
