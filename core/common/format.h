// Number formatting that does not depend on the global locale.
#pragma once

#include <string>

namespace busboy {

// `value` with `decimals` digits after the point, e.g. formatFixed(0.0451, 3) == "0.045".
std::string formatFixed(double value, int decimals);
// A length for messages, millimetre precision: formatMetres(0.0451) == "0.045 m".
std::string formatMetres(double metres);

}  // namespace busboy
