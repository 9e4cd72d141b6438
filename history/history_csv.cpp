#include "history_csv.h"

#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>

namespace busboy {
namespace {

std::string number(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string();
}
std::string number(const std::optional<double>& value) {
  return value ? number(*value) : std::string();
}
std::string number(const std::optional<int>& value) {
  return value ? std::to_string(*value) : std::string();
}

void writeRow(std::ostream& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out << ',';
    out << csvField(fields[i]);
  }
  out << "\r\n";
}

}  // namespace

std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

std::vector<std::string> csvColumns() {
  std::vector<std::string> columns = {
      "id",     "started_at", "ended_at",      "status",      "policy",  "mode",
      "seed",   "tier",       "scene_index",   "table_label", "cell",    "simulated",
      "source", "time_s",     "opt",           "elapsed_s",   "actions", "trips",
      "binned", "dropped",    "left_on_table", "failures",    "cleared", "fault"};
  for (const Primitive p : kPrimitives) columns.emplace_back(toString(p));
  columns.emplace_back("skipped");
  return columns;
}

void writeRunsCsv(std::ostream& out, const std::vector<RunSummary>& runs,
                  const std::vector<std::size_t>& rows) {
  writeRow(out, csvColumns());
  for (const std::size_t i : rows) {
    const RunSummary& r = runs.at(i);
    std::vector<std::string> fields = {std::to_string(r.id),
                                       r.started_at,
                                       r.ended_at,
                                       r.status,
                                       r.policy,
                                       r.mode,
                                       std::to_string(r.seed),
                                       r.tier ? tierLabel(*r.tier) : std::string(),
                                       number(r.scene_index),
                                       r.table_label,
                                       r.cell,
                                       r.simulated ? "1" : "0",
                                       r.source,
                                       number(r.time_s),
                                       number(r.opt),
                                       number(r.elapsed_s),
                                       std::to_string(r.actions),
                                       std::to_string(r.trips),
                                       std::to_string(r.binned),
                                       std::to_string(r.dropped),
                                       std::to_string(r.left_on_table),
                                       std::to_string(r.failures),
                                       r.cleared ? "1" : "0",
                                       r.fault};
    for (const Primitive p : kPrimitives) fields.push_back(std::to_string(r.counts[p]));
    fields.push_back(std::to_string(r.counts.skipped));
    writeRow(out, fields);
  }
}

void exportRunsCsv(const std::filesystem::path& path, const std::vector<RunSummary>& runs,
                   const std::vector<std::size_t>& rows) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);  // binary: the CRLF stays as written
  if (!out)
    throw HistoryError(path.string() + ": cannot write the CSV file: " + std::strerror(errno));
  writeRunsCsv(out, runs, rows);
  out.flush();
  if (!out)
    throw HistoryError(path.string() + ": writing the CSV file failed: " + std::strerror(errno));
}

}  // namespace busboy
