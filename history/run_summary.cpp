#include "run_summary.h"

#include <chrono>
#include <cstdio>

#include "scenario/tiers.h"

namespace busboy {
namespace {

// Reads `count` decimal digits at `pos`; nullopt when any is not a digit.
std::optional<int> digits(std::string_view text, std::size_t pos, std::size_t count) {
  if (pos + count > text.size()) return std::nullopt;
  int value = 0;
  for (std::size_t i = pos; i < pos + count; ++i) {
    const char c = text[i];
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

std::optional<std::chrono::sys_days> dayOf(std::string_view text) {
  if (text.size() < 10 || text[4] != '-' || text[7] != '-') return std::nullopt;
  const auto y = digits(text, 0, 4);
  const auto m = digits(text, 5, 2);
  const auto d = digits(text, 8, 2);
  if (!y || !m || !d) return std::nullopt;
  const std::chrono::year_month_day ymd{std::chrono::year(*y),
                                        std::chrono::month(static_cast<unsigned>(*m)),
                                        std::chrono::day(static_cast<unsigned>(*d))};
  if (!ymd.ok()) return std::nullopt;
  return std::chrono::sys_days(ymd);
}

}  // namespace

std::string_view toString(Primitive primitive) {
  switch (primitive) {
    case Primitive::Grasp: return "grasp";
    case Primitive::MultiGrasp: return "multi-grasp";
    case Primitive::Pull: return "pull";
    case Primitive::Stack: return "stack";
    case Primitive::PullGrasp: return "pull-grasp";
    case Primitive::StackGrasp: return "stack-grasp";
  }
  return "unknown";
}

std::optional<Primitive> parsePrimitive(std::string_view kind) {
  for (const Primitive p : kPrimitives) {
    if (toString(p) == kind) return p;
  }
  return std::nullopt;
}

std::string tierLabel(int tier) {
  for (const Tier t : allTiers()) {
    if (static_cast<int>(t) == tier) return std::string(toString(t));
  }
  if (tier == static_cast<int>(Tier::Banquet)) return std::string(toString(Tier::Banquet));
  return "?" + std::to_string(tier);
}

std::string tierGroup(const std::optional<int>& tier) {
  return tier ? "Tier " + tierLabel(*tier) : "no tier";
}

std::optional<std::int64_t> parseIsoUtcMs(std::string_view text) {
  const auto day = dayOf(text);
  if (!day) return std::nullopt;
  std::int64_t ms = static_cast<std::int64_t>(day->time_since_epoch().count()) * 86'400'000;
  if (text.size() == 10) return ms;
  if (text[10] != 'T' && text[10] != ' ') return std::nullopt;
  const auto h = digits(text, 11, 2);
  const auto mi = digits(text, 14, 2);
  const auto s = digits(text, 17, 2);
  if (!h || !mi || !s || text[13] != ':' || text[16] != ':' || *h > 23 || *mi > 59 || *s > 60)
    return std::nullopt;
  ms += (static_cast<std::int64_t>(*h) * 3600 + *mi * 60 + *s) * 1000;
  std::size_t pos = 19;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    int scale = 100;
    while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') {
      ms += (text[pos] - '0') * scale;
      scale /= 10;
      ++pos;
    }
  }
  const std::string_view zone = text.substr(pos);
  if (!zone.empty() && zone != "Z" && zone != "+00:00")
    return std::nullopt;  // the log writes UTC only
  return ms;
}

std::optional<int> parseIsoDay(std::string_view text) {
  if (text.size() != 10) return std::nullopt;
  const auto day = dayOf(text);
  if (!day) return std::nullopt;
  return static_cast<int>(day->time_since_epoch().count());
}

int utcDay(std::int64_t ms) {
  constexpr std::int64_t kMsPerDay = 86'400'000;
  return static_cast<int>(ms >= 0 ? ms / kMsPerDay : -((-ms + kMsPerDay - 1) / kMsPerDay));
}

std::string isoDay(int day) {
  const std::chrono::year_month_day ymd{std::chrono::sys_days(std::chrono::days(day))};
  char out[16];
  std::snprintf(out, sizeof out, "%04d-%02u-%02u", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()));
  return out;
}

}  // namespace busboy
