// Table I of the paper (physical experiments, 3 trials per tier and policy): the figures busboy
// is compared with and its time model is calibrated against.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace busboy {

struct PaperRow {
  std::string_view tier;    // "0-cups", "0-bowls", "0-utensils", "1", "2"
  std::string_view policy;  // "random", "stack", "pull"
  double time_s;
  double opt;
  int failures;  // over the 3 trials
};

std::span<const PaperRow> paperTableOne();
std::optional<PaperRow> paperRow(std::string_view tier, std::string_view policy);

}  // namespace busboy
