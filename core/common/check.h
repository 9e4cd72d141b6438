// Always-on invariant checks (kept in release builds, as in Drake): a broken invariant is a bug
// in busboy, reported with the condition and the place, never silently ignored.
#pragma once

#include <stdexcept>
#include <string>

namespace busboy {

// Thrown when an internal invariant does not hold.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throwInternalError(const char* condition, const char* file, int line,
                                     const std::string& detail);

}  // namespace busboy

#define BUSBOY_CHECK(condition, detail)                                                       \
  do {                                                                                        \
    if (!(condition)) ::busboy::throwInternalError(#condition, __FILE__, __LINE__, (detail)); \
  } while (false)
