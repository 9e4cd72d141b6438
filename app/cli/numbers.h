// Number parsing shared by the command-line tools: the whole text must be the number.
#pragma once

#include <charconv>
#include <string>

namespace busboy {

template <typename T>
bool parseNumber(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace busboy
