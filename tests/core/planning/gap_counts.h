// How far results are above the exhaustive reference (exhaustive_reference.h), as counts of
// tables by gap: shared by the tests and the optimum_scan tool.
#pragma once

#include <algorithm>
#include <string>

#include "common/format.h"

namespace busboy::test {

// How far a set of results is above the reference, as counts of scenes by gap.
struct GapCounts {
  int exact = 0;       // within 1e-6 s
  int small = 0;       // above, by at most 0.1%
  int medium = 0;      // by more than 0.1%, at most 0.5%
  int large = 0;       // by more than 0.5%
  double worst = 0.0;  // largest gap
  void add(double value, double reference) {
    const double gap = value / reference - 1.0;
    worst = std::max(worst, gap);
    if (value <= reference + 1e-6) {
      ++exact;
    } else if (gap <= 0.001) {
      ++small;
    } else if (gap <= 0.005) {
      ++medium;
    } else {
      ++large;
    }
  }
  std::string summary() const {
    return std::to_string(exact) + " exact, " + std::to_string(small) + " up to 0.1%, " +
           std::to_string(medium) + " up to 0.5%, " + std::to_string(large) +
           " above 0.5%; worst " + formatFixed(100.0 * worst, 3) + "%";
  }
};

}  // namespace busboy::test
