#include "eval/episode_report.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <tuple>

namespace busboy {
namespace {

using Json = nlohmann::json;

const Json& field(const Json& json, const char* key, const std::string& where) {
  if (!json.is_object()) throw std::runtime_error(where + ": expected an object");
  const auto found = json.find(key);
  if (found == json.end()) throw std::runtime_error(where + ": no '" + key + "'");
  return *found;
}

double number(const Json& json, const char* key, const std::string& where) {
  const Json& v = field(json, key, where);
  if (!v.is_number())
    throw std::runtime_error(where + "." + key + ": expected a number, got " + v.dump());
  return v.get<double>();
}

int whole(const Json& json, const char* key, const std::string& where) {
  const Json& v = field(json, key, where);
  if (!v.is_number_integer())
    throw std::runtime_error(where + "." + key + ": expected a whole number, got " + v.dump());
  return v.get<int>();
}

std::string text(const Json& json, const char* key, const std::string& where) {
  const Json& v = field(json, key, where);
  if (!v.is_string())
    throw std::runtime_error(where + "." + key + ": expected a string, got " + v.dump());
  return v.get<std::string>();
}

std::optional<double> optionalNumber(const Json& json, const char* key, const std::string& where) {
  if (field(json, key, where).is_null()) return std::nullopt;
  return number(json, key, where);
}

Json optionalJson(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// The index of `value` in `values`; `what` names the kind for the message.
template <typename T>
std::size_t indexOf(const std::vector<T>& values, const T& value, const std::string& what,
                    const std::string& shown) {
  const auto found = std::find(values.begin(), values.end(), value);
  if (found == values.end())
    throw std::runtime_error("an episode of " + what + " " + shown + ", which no row has");
  return static_cast<std::size_t>(found - values.begin());
}

template <typename T>
void addOnce(std::vector<T>& values, const T& value) {
  if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
}

}  // namespace

Json episodeJson(const EpisodeReport& e) {
  const RunMetrics& m = e.metrics;
  return {{"bin_delay_s", e.bin_delay_s},
          {"tier", e.tier},
          {"scene", e.scene},
          {"policy", e.policy},
          {"seed", e.seed},
          {"items", m.items},
          {"actions", m.actions},
          {"trips", m.trips},
          {"binned", m.binned},
          {"dropped", m.dropped},
          {"left_on_table", m.left_on_table},
          {"failures", m.failures},
          {"cleared", m.cleared},
          {"time_s", m.time_s},
          {"opt", m.opt},
          {"optimal_time_s", optionalJson(e.optimal_time_s)},
          {"optimal_trips", optionalJson(e.optimal_trips)}};
}

EpisodeReport episodeFromJson(const Json& json, const std::string& where) {
  EpisodeReport e;
  e.bin_delay_s = number(json, "bin_delay_s", where);
  e.tier = text(json, "tier", where);
  e.scene = whole(json, "scene", where);
  if (e.scene < 0)
    throw std::runtime_error(where + ".scene: expected a non-negative index, got " +
                             std::to_string(e.scene));
  e.policy = text(json, "policy", where);
  const Json& seed = field(json, "seed", where);
  if (!seed.is_number_unsigned())
    throw std::runtime_error(where + ".seed: expected a non-negative whole number, got " +
                             seed.dump());
  e.seed = seed.get<std::uint64_t>();
  RunMetrics& m = e.metrics;
  m.policy = e.policy;
  m.seed = e.seed;
  m.items = whole(json, "items", where);
  m.actions = whole(json, "actions", where);
  m.trips = whole(json, "trips", where);
  m.binned = whole(json, "binned", where);
  m.dropped = whole(json, "dropped", where);
  m.left_on_table = whole(json, "left_on_table", where);
  m.failures = whole(json, "failures", where);
  const Json& cleared = field(json, "cleared", where);
  if (!cleared.is_boolean())
    throw std::runtime_error(where + ".cleared: expected true or false, got " + cleared.dump());
  m.cleared = cleared.get<bool>();
  m.time_s = number(json, "time_s", where);
  m.opt = number(json, "opt", where);
  e.optimal_time_s = optionalNumber(json, "optimal_time_s", where);
  e.optimal_trips = optionalNumber(json, "optimal_trips", where);
  return e;
}

TableLayout layoutOf(const std::vector<EvaluationRow>& rows) {
  TableLayout layout;
  for (const EvaluationRow& r : rows) {
    addOnce(layout.bin_delays_s, r.bin_delay_s);
    addOnce(layout.tiers, r.tier);
    addOnce(layout.policies, r.policy);
  }
  return layout;
}

TableLayout layoutOfConfig(const Json& config) {
  const auto list = [&](const char* key, bool (Json::*is)() const noexcept,
                        const char* of) -> const Json& {
    const Json& v = field(config, key, "config");
    const bool ok = v.is_array() &&
                    std::all_of(v.begin(), v.end(), [&](const Json& item) { return (item.*is)(); });
    if (!ok)
      throw std::runtime_error(std::string("config.") + key + ": expected a list of " + of +
                               ", got " + v.dump());
    return v;
  };
  TableLayout layout;
  if (text(config, "time_model", "config") == "simple") {
    layout.bin_delays_s = {0.0};
  } else {
    for (const Json& d : list("bin_delays_s", &Json::is_number, "numbers"))
      layout.bin_delays_s.push_back(d.get<double>());
  }
  const Json& scene_file = field(config, "scene_file", "config");
  if (scene_file.is_string()) {
    layout.tiers = {std::filesystem::path(scene_file.get<std::string>()).stem().string()};
  } else {
    for (const Json& t : list("tiers", &Json::is_string, "names"))
      layout.tiers.push_back(t.get<std::string>());
  }
  for (const Json& p : list("policies", &Json::is_string, "names"))
    layout.policies.push_back(p.get<std::string>());
  return layout;
}

std::vector<EvaluationRow> rowsOf(const TableLayout& layout,
                                  const std::vector<EpisodeReport>& episodes) {
  // Each table's episodes as the evaluation holds them: sets are the tiers, scenes their indices.
  std::vector<std::vector<EpisodeResult>> tables(layout.bin_delays_s.size());
  for (const EpisodeReport& e : episodes) {
    const std::size_t table =
        indexOf(layout.bin_delays_s, e.bin_delay_s, "bin delay", std::to_string(e.bin_delay_s));
    EpisodeResult r;
    r.set = indexOf(layout.tiers, e.tier, "tier", "'" + e.tier + "'");
    r.scene = static_cast<std::size_t>(e.scene);
    r.policy = indexOf(layout.policies, e.policy, "policy", "'" + e.policy + "'");
    r.seed = e.seed;
    r.metrics = e.metrics;
    r.optimal_time_s = e.optimal_time_s;
    r.optimal_trips = e.optimal_trips;
    tables[table].push_back(std::move(r));
  }
  std::vector<EvaluationRow> rows;
  for (std::size_t d = 0; d < tables.size(); ++d) {
    std::vector<EpisodeResult>& table = tables[d];
    std::sort(table.begin(), table.end(), [](const EpisodeResult& a, const EpisodeResult& b) {
      return std::tie(a.set, a.scene, a.policy) < std::tie(b.set, b.scene, b.policy);
    });
    for (EvaluationRow& row : summariseEpisodes(layout.tiers, layout.policies, table)) {
      row.bin_delay_s = layout.bin_delays_s[d];
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::vector<std::size_t> logOrder(const TableLayout& layout,
                                  const std::vector<EpisodeReport>& episodes) {
  using Key = std::tuple<std::size_t, std::size_t, std::size_t, int>;
  std::vector<std::pair<Key, std::size_t>> keyed;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const EpisodeReport& e = episodes[i];
    keyed.emplace_back(
        Key{indexOf(layout.bin_delays_s, e.bin_delay_s, "bin delay", std::to_string(e.bin_delay_s)),
            indexOf(layout.tiers, e.tier, "tier", "'" + e.tier + "'"),
            indexOf(layout.policies, e.policy, "policy", "'" + e.policy + "'"), e.scene},
        i);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order;
  for (const auto& [key, i] : keyed) order.push_back(i);
  return order;
}

}  // namespace busboy
