// Comma-separated lists on the command line, shared by the tools: the items as written, and the
// tiers they name.
#pragma once

#include <optional>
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

// "all" or tiers by name; nullopt with `error` set (naming the option) for an unknown one.
inline std::optional<std::vector<Tier>> parseTierList(const std::string& option, const std::string& text,
                                                      std::string& error) {
  if (text == "all") return std::vector<Tier>(allTiers().begin(), allTiers().end());
  std::vector<Tier> tiers;
  for (const std::string& name : splitList(text)) {
    const auto tier = parseTier(name);
    if (!tier) {
      error = option + ": unknown tier '" + name + "' (expected all or " + tierList() + ")";
      return std::nullopt;
    }
    tiers.push_back(*tier);
  }
  return tiers;
}

}  // namespace busboy
