// Number formatting that does not depend on the global locale.
#pragma once

#include <string>

namespace busboy {

// `value` with `decimals` digits after the point, e.g. formatFixed(0.0451, 3) == "0.045".
std::string formatFixed(double value, int decimals);
// A length for messages, millimetre precision: formatMetres(0.0451) == "0.045 m".
std::string formatMetres(double metres);
// A duration for people, a tenth of a second: formatSeconds(12.34) == "12.3 s".
std::string formatSeconds(double seconds);
// A point for messages, millimetre precision: "(0.100, -0.050, 0.065)" or "(0.100, -0.050)".
std::string formatPoint(double x, double y, double z);
std::string formatPoint(double x, double y);

}  // namespace busboy
