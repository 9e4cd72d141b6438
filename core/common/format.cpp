#include "common/format.h"

#include <cstdio>

namespace busboy {

std::string formatFixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string formatMetres(double metres) { return formatFixed(metres, 3) + " m"; }

}  // namespace busboy
