#include "perception/tracker.h"

#include <algorithm>
#include <map>
#include <set>

#include "perception/greedy_match.h"

namespace busboy {
namespace {

std::string prefix(const Item& item) { return std::string(typeName(item)); }

// The number after the last '-' of an id like "cup-12", or 0.
int serial(const std::string& id) {
  const auto dash = id.rfind('-');
  if (dash == std::string::npos) return 0;
  try {
    return std::stoi(id.substr(dash + 1));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

TrackResult trackItems(const TableState& expected, const TableState& detected,
                       const TrackerParameters& parameters) {
  const std::vector<Item> before = expected.allItems();
  const std::vector<Item> seen = detected.allItems();
  // Same kind, model and variant, within the gate, nearest first.
  const std::vector<std::optional<std::size_t>> of_seen = greedyMatch(
      seen.size(), before.size(), [&](std::size_t s, std::size_t b) -> std::optional<double> {
        if (before[b].kind != seen[s].kind || before[b].model != seen[s].model ||
            before[b].variant != seen[s].variant) {
          return std::nullopt;
        }
        const double d = distance(before[b].centre(), seen[s].centre());
        if (d > parameters.gate) return std::nullopt;
        return d;
      });
  std::vector<int> match(seen.size(), -1);
  std::vector<bool> taken(before.size(), false);
  for (std::size_t s = 0; s < seen.size(); ++s) {
    if (!of_seen[s]) continue;
    match[s] = static_cast<int>(*of_seen[s]);
    taken[*of_seen[s]] = true;
  }
  TrackResult result;
  std::map<std::string, int> next_serial;
  for (const Item& it : before)
    next_serial[prefix(it)] = std::max(next_serial[prefix(it)], serial(it.id));
  std::map<std::string, std::string> renamed;  // provisional id -> tracked id
  for (std::size_t s = 0; s < seen.size(); ++s) {
    if (match[s] >= 0) {
      const Item& was = before[static_cast<std::size_t>(match[s])];
      renamed[seen[s].id] = was.id;
      result.matched.push_back(was.id);
      if (distance(was.centre(), seen[s].centre()) > parameters.moved_when)
        result.moved.push_back(was.id);
    } else {
      const std::string p = prefix(seen[s]);
      const std::string id = p + "-" + std::to_string(++next_serial[p]);
      renamed[seen[s].id] = id;
      result.appeared.push_back(id);
    }
  }
  for (std::size_t b = 0; b < before.size(); ++b) {
    if (!taken[b]) result.vanished.push_back(before[b].id);
  }
  std::vector<Stack> stacks = detected.stacks();
  for (Stack& stack : stacks) {
    for (Item& it : stack.items) it.id = renamed.at(it.id);
  }
  result.state = TableState(detected, std::move(stacks));
  return result;
}

}  // namespace busboy
