#include "sim/report.h"

#include <algorithm>

#include "common/format.h"
#include "sim/paper_table.h"

namespace busboy {
namespace {

std::string ratio(const std::optional<double>& r, int decimals) {
  return r ? formatFixed(*r, decimals) : std::string("n/a");
}

// RFC 4180: a field with a comma, a quote or a line break is quoted, quotes doubled.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string markdownTable(const std::vector<EvaluationRow>& rows, bool with_paper) {
  std::string out =
      "| Tier | Policy | Scenes | Time (s) | Objects per Trip | Failures | Time Ratio | OpT Ratio | "
      "Cleared |";
  const bool with_optimum = std::any_of(rows.begin(), rows.end(), [](const EvaluationRow& r) {
    return r.optimal_time_s.has_value();
  });
  if (with_optimum) out += " Opt. Time (s) | Opt. Gap | Opt. Trips |";
  if (with_paper) out += " Paper Time (s) | Paper OpT |";
  out += "\n|---|---|---:|---:|---:|---:|---:|---:|---:|";
  if (with_optimum) out += "---:|---:|---:|";
  out += with_paper ? "---:|---:|\n" : "\n";
  std::string previous_tier;
  for (const EvaluationRow& row : rows) {
    const bool baseline = row.policy == "random";
    out += "| " + (row.tier == previous_tier ? std::string() : row.tier) + " | " + row.policy +
           " | " + std::to_string(row.scenes) + " | " + formatFixed(row.time_s, 1) + " | " +
           formatFixed(row.opt, 2) + " | " + std::to_string(row.failures) + " | " +
           (baseline ? "-" : ratio(row.time_ratio, 2)) + " | " +
           (baseline ? "-" : ratio(row.opt_ratio, 2)) + " | " +
           formatFixed(100.0 * row.cleared, 0) + "% |";
    if (with_optimum) {
      out += row.optimal_time_s
                 ? " " + formatFixed(*row.optimal_time_s, 1) + " | " +
                       formatFixed(100.0 * row.optimum_gap.value_or(0.0), 1) + "% | " +
                       formatFixed(row.optimal_trips.value_or(0.0), 2) + " |"
                 : std::string(" | | |");
    }
    if (with_paper) {
      const auto paper = paperRow(row.tier, row.policy);
      out += paper ? " " + formatFixed(paper->time_s, 1) + " | " + formatFixed(paper->opt, 1) + " |"
                   : std::string(" | |");
    }
    out += "\n";
    previous_tier = row.tier;
  }
  return out;
}

nlohmann::json noiseJson(const NoiseModel& n) {
  return {{"stack_placement_sigma", n.stack_placement_sigma},
          {"pull_end_sigma", n.pull_end_sigma},
          {"pull_rotation_sigma", n.pull_rotation_sigma},
          {"grasp_failure_base", n.grasp_failure_base},
          {"grasp_failure_spread", n.grasp_failure_spread},
          {"grasp_failure_exponent", n.grasp_failure_exponent},
          {"drop_share", n.drop_share},
          {"multi_grasp_slip", n.multi_grasp_slip},
          {"utensil_slip", n.utensil_slip},
          {"carry_along", n.carry_along}};
}

nlohmann::json evaluationJson(const nlohmann::json& config,
                              const std::vector<EvaluationRow>& rows) {
  nlohmann::json out;
  out["config"] = config;
  out["rows"] = nlohmann::json::array();
  for (const EvaluationRow& row : rows) {
    nlohmann::json r;
    r["tier"] = row.tier;
    r["bin_delay_s"] = row.bin_delay_s;
    r["policy"] = row.policy;
    r["scenes"] = row.scenes;
    r["time_s"] = row.time_s;
    r["opt"] = row.opt;
    r["failures"] = row.failures;
    r["time_ratio"] = row.time_ratio ? nlohmann::json(*row.time_ratio) : nlohmann::json(nullptr);
    r["opt_ratio"] = row.opt_ratio ? nlohmann::json(*row.opt_ratio) : nlohmann::json(nullptr);
    r["cleared"] = row.cleared;
    r["trips"] = row.trips;
    r["actions"] = row.actions;
    const auto optional = [](const std::optional<double>& v) {
      return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    r["optimal_time_s"] = optional(row.optimal_time_s);
    r["optimal_trips"] = optional(row.optimal_trips);
    r["optimum_gap"] = optional(row.optimum_gap);
    out["rows"].push_back(std::move(r));
  }
  return out;
}

std::string evaluationCsv(const std::vector<EvaluationRow>& rows) {
  std::string out =
      "tier,bin_delay_s,policy,scenes,time_s,opt,failures,time_ratio,opt_ratio,cleared,trips,actions\n";
  for (const EvaluationRow& row : rows) {
    out += csvField(row.tier) + "," + formatFixed(row.bin_delay_s, 1) + "," + csvField(row.policy) +
           "," + std::to_string(row.scenes) + "," + formatFixed(row.time_s, 3) + "," +
           formatFixed(row.opt, 4) + "," + std::to_string(row.failures) + "," +
           (row.time_ratio ? formatFixed(*row.time_ratio, 4) : std::string()) + "," +
           (row.opt_ratio ? formatFixed(*row.opt_ratio, 4) : std::string()) + "," +
           formatFixed(row.cleared, 4) + "," + formatFixed(row.trips, 3) + "," +
           formatFixed(row.actions, 3) + "\n";
  }
  return out;
}

}  // namespace busboy
