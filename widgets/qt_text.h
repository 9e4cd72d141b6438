// The console's numbers as Qt text, in the engine's locale-free formats (common/format.h).
#pragma once

#include <QString>

#include "common/format.h"

namespace busboy {

// A duration in seconds, a tenth of a second: "12.3 s".
inline QString secondsText(double seconds) {
  return QString::fromStdString(formatSeconds(seconds));
}

}  // namespace busboy
