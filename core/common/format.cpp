#include "common/format.h"

#include <cstdio>

namespace busboy {

std::string formatFixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string formatMetres(double metres) { return formatFixed(metres, 3) + " m"; }

std::string formatSeconds(double seconds) { return formatFixed(seconds, 1) + " s"; }

std::string formatPoint(double x, double y, double z) {
  return "(" + formatFixed(x, 3) + ", " + formatFixed(y, 3) + ", " + formatFixed(z, 3) + ")";
}

std::string formatPoint(double x, double y) {
  return "(" + formatFixed(x, 3) + ", " + formatFixed(y, 3) + ")";
}

}  // namespace busboy
