// One run of the run log as the History dock holds it: the summary row of `runs` (no scene, no
// parameters: those stay in the database until a run is compared) and how many actions of each
// primitive it executed. Times are UTC; figures in SI units (s).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace busboy {

// A History operation that cannot be done (a file that cannot be written, a compare of one
// run); the message names the file or the value.
class HistoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The action primitives as the log names them (planning/action.h actionName).
enum class Primitive { Grasp, MultiGrasp, Pull, Stack, PullGrasp, StackGrasp };
inline constexpr std::size_t kPrimitiveCount = 6;
inline constexpr std::array<Primitive, kPrimitiveCount> kPrimitives = {
    Primitive::Grasp, Primitive::MultiGrasp, Primitive::Pull,
    Primitive::Stack, Primitive::PullGrasp,  Primitive::StackGrasp};
std::string_view toString(Primitive primitive);  // "grasp", "multi-grasp", ...
std::optional<Primitive> parsePrimitive(std::string_view kind);

// Executed actions per primitive (skips are not executed; they are counted apart).
struct ActionCounts {
  std::array<int, kPrimitiveCount> executed{};
  int skipped = 0;
  int other = 0;  // executed actions of a kind this build does not know
  int& operator[](Primitive p) { return executed[static_cast<std::size_t>(p)]; }
  int operator[](Primitive p) const { return executed[static_cast<std::size_t>(p)]; }
  bool operator==(const ActionCounts&) const = default;
};

struct RunSummary {
  std::int64_t id = 0;
  std::string started_at;  // ISO 8601, UTC, as logged
  std::string ended_at;    // empty while running
  // started_at read: milliseconds since 1970-01-01T00:00Z, and the UTC day (days since then);
  // nullopt when the text is no ISO 8601 time.
  std::optional<std::int64_t> started_ms;
  std::optional<int> day;
  std::string status;  // running, done, aborted, faulted, interrupted
  std::string policy;
  std::string mode;
  std::uint64_t seed = 0;
  std::string cell;
  bool simulated = true;
  std::string source;       // live, batch
  std::optional<int> tier;  // Tier as int (scenario/tiers.h)
  std::optional<int> scene_index;
  std::string table_label;
  // The figures: nullopt until the run ended (a run still going, or interrupted before its end).
  std::optional<double> time_s;  // the actions' measured time, s
  std::optional<double> opt;     // objects per trip
  double elapsed_s = 0.0;        // wall clock, pauses included, s
  int actions = 0;
  int trips = 0;
  int binned = 0;
  int dropped = 0;
  int left_on_table = 0;
  int failures = 0;
  bool cleared = false;
  std::string fault;
  ActionCounts counts;  // from the actions table
};

// The name of a run's table group in the charts and the filter: "Tier 2", "Tier 0-cups", or
// "no tier" for a scene file.
std::string tierGroup(const std::optional<int>& tier);
std::string tierLabel(int tier);  // "2", "0-cups"; "?7" for an index this build does not know

// "2024-05-01T10:00:00.123Z" (or +00:00, or no zone: UTC) read as milliseconds since the epoch.
std::optional<std::int64_t> parseIsoUtcMs(std::string_view text);
// Days since 1970-01-01 and back; "2024-05-01" both ways.
std::optional<int> parseIsoDay(std::string_view text);
std::string isoDay(int day);
// The UTC day (days since 1970-01-01) of a time in ms since the epoch.
int utcDay(std::int64_t ms);

}  // namespace busboy
