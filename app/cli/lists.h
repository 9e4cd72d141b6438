// Comma-separated lists on the command line, shared by the tools: the items as written, and the
// names of the tiers they may hold (read by cli::tiers() in cli/value_readers.h).
#pragma once

#include <string>
#include <vector>

#include "scenario/tiers.h"

namespace busboy {

// "a,b,,c" -> {"a", "b", "", "c"}: empty items are kept, for the caller to refuse.
inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  for (const char c : text) {
    if (c == ',') {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

// The paper's tiers by name, comma-separated.
inline std::string tierList() {
  std::string names;
  for (const Tier t : allTiers()) names += (names.empty() ? "" : ", ") + std::string(toString(t));
  return names;
}

}  // namespace busboy
