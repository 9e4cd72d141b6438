#include "perception/tracker.h"

#include <algorithm>
#include <map>
#include <set>

namespace busboy {
namespace {

std::string prefix(const Item& item) {
  if (item.kind == Kind::Utensil) return std::string(toString(item.variant));
  return std::string(toString(item.kind));
}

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

TrackResult trackItems(const TableState& expected, const TableState& detected, const TrackerParameters& parameters) {
  const std::vector<Item> before = expected.allItems();
  const std::vector<Item> seen = detected.allItems();
  struct Pair {
    double d;
    std::size_t b;
    std::size_t s;
  };
  std::vector<Pair> pairs;
  for (std::size_t b = 0; b < before.size(); ++b) {
    for (std::size_t s = 0; s < seen.size(); ++s) {
      if (before[b].kind != seen[s].kind || before[b].variant != seen[s].variant) continue;
      const double d = distance(before[b].centre(), seen[s].centre());
      if (d <= parameters.gate) pairs.push_back({d, b, s});
    }
  }
  // Nearest pairs first; ties by order, so the result does not depend on the sort's stability.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d < b.d || (a.d == b.d && (a.b < b.b || (a.b == b.b && a.s < b.s)));
  });
  std::vector<int> match(seen.size(), -1);
  std::vector<bool> taken(before.size(), false);
  for (const Pair& p : pairs) {
    if (taken[p.b] || match[p.s] >= 0) continue;
    taken[p.b] = true;
    match[p.s] = static_cast<int>(p.b);
  }
  TrackResult result;
  std::map<std::string, int> next_serial;
  for (const Item& it : before) next_serial[prefix(it)] = std::max(next_serial[prefix(it)], serial(it.id));
  std::map<std::string, std::string> renamed;  // provisional id -> tracked id
  for (std::size_t s = 0; s < seen.size(); ++s) {
    if (match[s] >= 0) {
      const Item& was = before[static_cast<std::size_t>(match[s])];
      renamed[seen[s].id] = was.id;
      result.matched.push_back(was.id);
      if (distance(was.centre(), seen[s].centre()) > parameters.moved_when) result.moved.push_back(was.id);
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
  result.state = TableState(detected.table(), std::move(stacks));
  return result;
}

}  // namespace busboy
