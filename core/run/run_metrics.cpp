#include "run/run_metrics.h"

namespace busboy {

std::string_view toString(DecidedBy how) {
  switch (how) {
    case DecidedBy::Auto: return "auto";
    case DecidedBy::Stepped: return "stepped";
    case DecidedBy::Approved: return "approved";
    case DecidedBy::Skipped: return "skipped";
  }
  return "unknown";
}

void RunMetrics::add(const ActionEffects& effects, double seconds) {
  ++actions;
  trips += effects.trips;
  binned += static_cast<int>(effects.binned.size());
  dropped += static_cast<int>(effects.dropped.size());
  time_s += seconds;
}

void RunMetrics::finish(int left) {
  left_on_table = left;
  failures = dropped + left_on_table;
  cleared = binned == items;
  opt = trips > 0 ? static_cast<double>(binned) / trips : 0.0;
}

}  // namespace busboy
