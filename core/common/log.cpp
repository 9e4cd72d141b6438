#include "common/log.h"

#include <mutex>
#include <utility>

namespace busboy {
namespace {
std::mutex& sinkMutex() {
  static std::mutex m;
  return m;
}
LogSink& sinkSlot() {
  static LogSink sink;
  return sink;
}
}  // namespace

std::string_view toString(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "unknown";
}

void setLogSink(LogSink sink) {
  const std::lock_guard lock(sinkMutex());
  sinkSlot() = std::move(sink);
}

void log(LogLevel level, std::string_view message) {
  const std::lock_guard lock(sinkMutex());
  if (sinkSlot()) sinkSlot()(level, message);
}

}  // namespace busboy
