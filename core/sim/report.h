// The evaluation table in the forms the tools write: Markdown like the paper's Table I, JSON
// and CSV with one row per tier and policy.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/evaluation.h"
#include "sim/noise_model.h"

namespace busboy {

// with_paper adds the paper's Table I time and OpT beside each row that has a counterpart.
std::string markdownTable(const std::vector<EvaluationRow>& rows, bool with_paper = false);
nlohmann::json noiseJson(const NoiseModel& noise);
// {"config": config, "rows": [{"tier", "policy", "scenes", "time_s", "opt", "failures",
//  "time_ratio", "opt_ratio", "cleared", "trips", "actions", "optimal_time_s", "optimal_trips",
//  "optimum_gap"}]}; a missing ratio or optimum is null. The Markdown table adds the optimum's
//  columns (Opt. Time, Opt. Gap, Opt. Trips) when the rows have one; the CSV does not.
nlohmann::json evaluationJson(const nlohmann::json& config, const std::vector<EvaluationRow>& rows);
std::string evaluationCsv(const std::vector<EvaluationRow>& rows);

}  // namespace busboy
