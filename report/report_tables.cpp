#include "report_tables.h"

#include <algorithm>
#include <map>

#include "common/format.h"

namespace busboy {
namespace {

int policyRank(const std::string& policy) {
  static const char* const kOrder[] = {"random", "pull", "stack", "consolidate"};
  for (int i = 0; i < 4; ++i) {
    if (policy == kOrder[i]) return i;
  }
  return 4;
}

}  // namespace

std::string describeFilter(const HistoryFilter& f) {
  std::vector<std::string> parts;
  if (f.policy) parts.push_back("policy " + *f.policy);
  if (f.tier) parts.push_back(*f.tier == kNoTier ? "scene files" : tierGroup(*f.tier));
  if (!f.scene.empty()) parts.push_back("tables named like '" + f.scene + "'");
  if (f.simulated) parts.push_back(*f.simulated ? "simulated cell" : "robot");
  if (f.status) parts.push_back("status " + *f.status);
  if (f.source) parts.push_back(*f.source + " runs");
  if (f.from_day || f.to_day) {
    parts.push_back((f.from_day ? isoDay(*f.from_day) : std::string("the start")) + " to " +
                    (f.to_day ? isoDay(*f.to_day) : std::string("today")));
  }
  if (parts.empty()) return "every run";
  std::string out = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) out += ", " + parts[i];
  return out;
}

std::string meanWithSpread(const Spread& s, int decimals) {
  if (s.count == 0) return "-";
  std::string out = formatFixed(s.mean, decimals);
  if (s.count > 1) out += " ± " + formatFixed(s.stddev, decimals);
  return out;
}

std::vector<TableOneRow> tableOne(const std::vector<RunSummary>& runs,
                                  const std::vector<std::size_t>& shown) {
  struct Values {
    std::vector<double> time_s, opt;
    int failures = 0;
  };
  constexpr int kUntiered = 1 << 30;
  std::map<std::pair<int, std::string>, Values> cells;
  for (const std::size_t i : shown) {
    const RunSummary& r = runs.at(i);
    if (!r.time_s || !r.opt) continue;
    Values& v = cells[{r.tier.value_or(kUntiered), r.policy}];
    v.time_s.push_back(*r.time_s);
    v.opt.push_back(*r.opt);
    v.failures += r.failures;
  }
  std::vector<std::pair<int, TableOneRow>> rows;
  for (const auto& [key, v] : cells) {
    TableOneRow row;
    row.group = tierGroup(key.first == kUntiered ? std::nullopt : std::optional<int>(key.first));
    row.policy = key.second;
    row.runs = static_cast<int>(v.time_s.size());
    row.time_s = spreadOf(v.time_s);
    row.opt = spreadOf(v.opt);
    row.failures_total = v.failures;
    row.failures = static_cast<double>(v.failures) / row.runs;
    rows.emplace_back(key.first, std::move(row));
  }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    const int ra = policyRank(a.second.policy), rb = policyRank(b.second.policy);
    return ra != rb ? ra < rb : a.second.policy < b.second.policy;
  });
  std::vector<TableOneRow> out;
  for (auto& [tier, row] : rows) out.push_back(std::move(row));
  for (TableOneRow& row : out) {
    const auto random = std::find_if(out.begin(), out.end(), [&](const TableOneRow& r) {
      return r.group == row.group && r.policy == "random";
    });
    if (random == out.end()) continue;
    if (row.time_s.mean > 0.0) row.time_ratio = random->time_s.mean / row.time_s.mean;
    if (random->opt.mean > 0.0) row.opt_ratio = row.opt.mean / random->opt.mean;
  }
  return out;
}

}  // namespace busboy
