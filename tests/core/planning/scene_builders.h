// Hand-made table states for the planning and simulation tests.
#pragma once

#include <algorithm>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "model/table_state.h"
#include "planning/planning_model.h"

namespace busboy {

// Readable failure messages: every stack bottom to top, "[id (x, y) ...]". GoogleTest finds
// the printer by this name.
// NOLINTNEXTLINE(readability-identifier-naming)
inline void PrintTo(const TableState& state, std::ostream* os) {
  for (const Stack& s : state.stacks()) {
    *os << "[";
    for (const Item& it : s.items) *os << " " << it.id << " (" << it.x << ", " << it.y << ")";
    *os << " ] ";
  }
}

}  // namespace busboy

namespace busboy::test {

inline Item cup(std::string id, double x, double y) {
  return Item{std::move(id), Kind::Cup, UtensilVariant::None, x, y, 0.0};
}
inline Item bowl(std::string id, double x, double y) {
  return Item{std::move(id), Kind::Bowl, UtensilVariant::None, x, y, 0.0};
}
inline Item fork(std::string id, double x, double y, double theta) {
  return Item{std::move(id), Kind::Utensil, UtensilVariant::Fork, x, y, theta};
}

// Every item its own stack of one.
inline TableState loose(std::vector<Item> items) {
  std::vector<Stack> stacks;
  stacks.reserve(items.size());
  for (Item& it : items) stacks.push_back(Stack{{std::move(it)}});
  return TableState(TableSize{}, std::move(stacks));
}

// One stack per inner list (bottom to top), in order.
inline TableState stacks(std::vector<std::vector<Item>> groups) {
  std::vector<Stack> out;
  out.reserve(groups.size());
  for (auto& g : groups) out.push_back(Stack{std::move(g)});
  return TableState(TableSize{}, std::move(out));
}

// The same stacks, in any order.
inline bool sameStacksAnyOrder(const TableState& a, const TableState& b) {
  if (a.table() != b.table() || a.stacks().size() != b.stacks().size()) return false;
  return std::is_permutation(a.stacks().begin(), a.stacks().end(), b.stacks().begin());
}

inline const PlanningModel& model() { return defaultPlanningModel(); }

}  // namespace busboy::test
