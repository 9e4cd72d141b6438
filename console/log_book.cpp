#include "log_book.h"

#include <algorithm>
#include <cctype>

#include "common/check.h"

namespace busboy {
namespace {

bool containsIgnoringCase(std::string_view text, std::string_view search) {
  if (search.empty()) return true;
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  return std::search(text.begin(), text.end(), search.begin(), search.end(),
                     [&](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

}  // namespace

LogBook::LogBook(std::size_t capacity) : capacity_(capacity) {
  BUSBOY_CHECK(capacity > 0, "a log book holds at least one entry");
}

void LogBook::add(LogEntry entry) {
  entries_.push_back(std::move(entry));
  if (entries_.size() > capacity_) {
    entries_.pop_front();
    ++dropped_;
  }
}

bool LogBook::matches(const LogEntry& e, LogLevel min_level, std::string_view search) {
  return e.level >= min_level && containsIgnoringCase(e.text, search);
}

std::vector<std::size_t> LogBook::filter(LogLevel min_level, std::string_view search) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (matches(entries_[i], min_level, search)) out.push_back(i);
  }
  return out;
}

std::string LogBook::text(const std::vector<std::size_t>& indices) const {
  std::string out;
  for (const std::size_t i : indices) {
    const LogEntry& e = entries_.at(i);
    std::string level(toString(e.level));
    std::transform(level.begin(), level.end(), level.begin(), [](char c) {
      return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    });
    out += e.time + "  " + level + "  " + e.text + "\n";
  }
  return out;
}

}  // namespace busboy
