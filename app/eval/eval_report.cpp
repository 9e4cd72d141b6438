#include "eval/eval_report.h"

#include "common/format.h"
#include "sim/report.h"

namespace busboy {

std::string tableReport(const nlohmann::json& config, double bin_delay_s,
                        const std::vector<EvaluationRow>& rows, bool paper) {
  const bool noise = config.at("noise") == "on";
  std::string out = "busboy-eval: " + std::to_string(config.at("scenes").get<int>()) +
                    (config.at("scene_file").is_null() ? " scenes per tier" : " runs") + ", seed " +
                    std::to_string(config.at("seed").get<std::uint64_t>()) + ", noise " +
                    (noise ? "on" : "off") + ", time model " +
                    config.at("time_model").get<std::string>();
  if (config.at("time_model") == "kinematic") {
    out += " (" + config.at("time_model_parameters").at("arm").get<std::string>() +
           "), bin delay " + formatFixed(bin_delay_s, 1) + " s each way";
  }
  if (config.at("devices") == "twin") out += ", actions executed on the twin's devices";
  const double drop_penalty_s = config.at("drop_penalty_s").get<double>();
  out += ", drop penalty " + formatFixed(drop_penalty_s, 0) + " s";
  if (config.at("perception") == "on")
    out += ", decisions from the perceived state of the twin camera's frames";
  if (const nlohmann::json& shard = config.value("shard", nlohmann::json()); shard.is_object()) {
    out += ", shard " + std::to_string(shard.at("index").get<int>()) + " of " +
           std::to_string(shard.at("count").get<int>());
  }
  out += "\n\n" + markdownTable(rows, paper && bin_delay_s == 0.0);
  // Every evaluation computes the optimum; with noise its gap needs reading with care.
  if (noise) {
    out += "\nOpt. Time is the least expected time, with every failure's retry and " +
           formatFixed(drop_penalty_s, 0) +
           " s per dropped item priced in; a measured time leaves the drops' cost out, so a policy "
           "that drops items "
           "can show a negative gap.\n";
  }
  return out;
}

std::string tablesReport(const nlohmann::json& config, const std::vector<EvaluationRow>& rows,
                         bool paper) {
  std::string out;
  for (const double delay : layoutOf(rows).bin_delays_s) {
    std::vector<EvaluationRow> table;
    for (const EvaluationRow& r : rows) {
      if (r.bin_delay_s == delay) table.push_back(r);
    }
    out += (out.empty() ? "" : "\n") + tableReport(config, delay, table, paper);
  }
  return out;
}

nlohmann::json evaluationDocument(const nlohmann::json& config,
                                  const std::vector<EvaluationRow>& rows,
                                  const std::vector<EpisodeReport>& episodes) {
  nlohmann::json document = evaluationJson(config, rows);
  nlohmann::json& list = document["episodes"] = nlohmann::json::array();
  for (const EpisodeReport& e : episodes) list.push_back(episodeJson(e));
  return document;
}

}  // namespace busboy
