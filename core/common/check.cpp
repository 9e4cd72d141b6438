#include "common/check.h"

namespace busboy {

void throwInternalError(const char* condition, const char* file, int line,
                        const std::string& detail) {
  std::string message = "internal error at ";
  message += file;
  message += ':';
  message += std::to_string(line);
  message += ": '";
  message += condition;
  message += "' does not hold";
  if (!detail.empty()) {
    message += ": ";
    message += detail;
  }
  throw InternalError(message);
}

}  // namespace busboy
