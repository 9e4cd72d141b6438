// What busboy-eval prints and writes, from the evaluation's configuration (as --json writes it)
// and its rows, so that a merge of shards prints and writes what the unsharded run did.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/episode_report.h"
#include "sim/evaluation.h"

namespace busboy {

// One bin delay's table as printed: the line saying how the rows were made, the Markdown table
// (with the paper's figures when `paper` and the delay is 0) and the note on the optimum's gap.
std::string tableReport(const nlohmann::json& config, double bin_delay_s,
                        const std::vector<EvaluationRow>& rows, bool paper);
// Every table of `rows`, one after the other.
std::string tablesReport(const nlohmann::json& config, const std::vector<EvaluationRow>& rows,
                         bool paper);

// --json's document: {"config", "rows", "episodes"} (sim/report.h's evaluationJson and the
// episodes of eval/episode_report.h).
nlohmann::json evaluationDocument(const nlohmann::json& config,
                                  const std::vector<EvaluationRow>& rows,
                                  const std::vector<EpisodeReport>& episodes);

}  // namespace busboy
