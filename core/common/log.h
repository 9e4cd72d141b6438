// The one logging facility of the libraries. Libraries never print: they call log(), and the
// application decides where messages go (stderr for the command-line tools, the log panel in the
// console). With no sink installed, messages are dropped.
#pragma once

#include <functional>
#include <string_view>

namespace busboy {

enum class LogLevel { Debug, Info, Warning, Error };

std::string_view toString(LogLevel level);

using LogSink = std::function<void(LogLevel, std::string_view message)>;

// Installs the sink for the whole process (thread-safe); an empty function removes it.
void setLogSink(LogSink sink);
void log(LogLevel level, std::string_view message);

}  // namespace busboy
