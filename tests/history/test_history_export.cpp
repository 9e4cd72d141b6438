// CSV export of the filtered runs: a header, RFC 4180 quoting, CRLF, empty fields for figures
// not known, numbers that read back the same; a file that cannot be written is named.
#include "history_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../support/temp_dir.h"
#include "history_filter.h"
#include "literal_database.h"
#include "run_history.h"

namespace busboy {
namespace {

using test::LiteralDatabase;
using test::RunRow;
using test::TempDir;
using ::testing::HasSubstr;

TEST(HistoryCsv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
}

TEST(HistoryCsv, TheFilteredRunsWithAHeaderRow) {
  const TempDir dir;
  const auto path = dir.path() / "runs.sqlite";
  LiteralDatabase db(path);
  RunRow a;
  a.table_label = "Tier 2, seed \"3\"";
  a.time_s = 0.1;  // no short decimal in binary: written so it reads back the same
  a.opt = 2.0 / 3.0;
  const std::int64_t ra = db.addRun(a);
  db.addAction(ra, 0, "stack-grasp", 1.0);
  db.addAction(ra, 1, "grasp", 0.0, "skipped", "skipped");
  RunRow b;
  b.policy = "consolidate";
  b.status = "interrupted";
  b.tier = std::nullopt;
  b.time_s = std::nullopt;
  b.opt = std::nullopt;
  db.addRun(b);
  RunRow c;
  c.policy = "pull";
  db.addRun(c);
  const std::vector<RunSummary> runs = RunHistory(path).readRuns();
  HistoryFilter f;
  f.status = "done";
  f.policy = "random";
  std::vector<std::size_t> rows = applyFilter(runs, f);  // run 1
  f = {};
  f.status = "interrupted";
  const std::vector<std::size_t> interrupted = applyFilter(runs, f);  // run 2, before it
  rows.insert(rows.begin(), interrupted.begin(), interrupted.end());

  std::ostringstream out;
  writeRunsCsv(out, runs, rows);
  const std::string csv = out.str();
  std::vector<std::string> lines;
  for (std::size_t b0 = 0, e = 0; (e = csv.find("\r\n", b0)) != std::string::npos; b0 = e + 2)
    lines.push_back(csv.substr(b0, e - b0));
  ASSERT_EQ(lines.size(), 3u);  // header and two runs; every line ends in CRLF
  EXPECT_EQ(csv.substr(csv.size() - 2), "\r\n");
  EXPECT_EQ(
      lines[0],
      "id,started_at,ended_at,status,policy,mode,seed,tier,scene_index,table_label,cell,simulated,source,"
      "time_s,opt,elapsed_s,actions,trips,binned,dropped,left_on_table,failures,cleared,fault,grasp,"
      "multi-grasp,pull,stack,pull-grasp,stack-grasp,skipped");
  EXPECT_THAT(
      lines[1],
      HasSubstr(
          ",interrupted,consolidate,auto,7,,,\"Tier 2, seed 1\",simulated cell (twin),1,live,,,1.5,"));
  EXPECT_THAT(
      lines[2],
      HasSubstr(
          "1,2024-05-01T10:00:00.000Z,2024-05-01T10:00:00.000Z,done,random,auto,7,2,,"
          "\"Tier 2, seed \"\"3\"\"\",simulated cell (twin),1,live,0.1,0.6666666666666666,1.5,"));
  EXPECT_THAT(lines[2], HasSubstr(",0,0,0,0,0,1,1"));  // grasp .. stack-grasp, skipped
}

TEST(HistoryCsv, ExportWritesTheFileAndNamesOneItCannotWrite) {
  const TempDir dir;
  std::vector<RunSummary> runs(1);
  runs[0].id = 5;
  runs[0].policy = "stack";
  exportRunsCsv(dir.path() / "out.csv", runs, {0});
  std::ifstream in(dir.path() / "out.csv", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.substr(0, 3), "id,");
  EXPECT_THAT(text, HasSubstr("\r\n5,"));
  const auto bad = dir.path() / "no such folder" / "out.csv";
  try {
    exportRunsCsv(bad, runs, {0});
    FAIL() << "wrote into a missing folder";
  } catch (const HistoryError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad.string()));
  }
}

}  // namespace
}  // namespace busboy
