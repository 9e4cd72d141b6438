// The Log panel's content without Qt: every message of the engine and the devices with its time
// and severity, bounded (the oldest go first on a long shift, and how many went is counted), and
// the filter the panel shows (at least a severity, containing a text, case-insensitive).
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "common/log.h"

namespace busboy {

struct LogEntry {
  std::string time;  // wall clock, "hh:mm:ss.zzz"
  LogLevel level = LogLevel::Info;
  std::string text;
};

class LogBook {
 public:
  explicit LogBook(std::size_t capacity = 20000);

  void add(LogEntry entry);
  std::size_t size() const { return entries_.size(); }
  const LogEntry& at(std::size_t i) const { return entries_.at(i); }
  std::size_t dropped() const { return dropped_; }

  // Indices of the entries at `min_level` or above whose text contains `search` (ignoring case;
  // an empty search matches all), oldest first.
  std::vector<std::size_t> filter(LogLevel min_level, std::string_view search) const;
  // Whether one entry passes that filter.
  static bool matches(const LogEntry& entry, LogLevel min_level, std::string_view search);
  // Those entries as lines, "time  LEVEL  text", for the clipboard.
  std::string text(const std::vector<std::size_t>& indices) const;

 private:
  std::size_t capacity_;
  std::deque<LogEntry> entries_;
  std::size_t dropped_ = 0;
};

}  // namespace busboy
