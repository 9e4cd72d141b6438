#include "model/scene_validation.h"

#include <map>

#include "common/format.h"
#include "model/scene_file.h"

namespace busboy {
namespace {

std::string label(const ParsedItem& p) {
  return "items[" + std::to_string(p.index) + "] (\"" + p.item.id + "\")";
}

}  // namespace

TableState assembleScene(const std::vector<ParsedItem>& items, const TableSize& table,
                         const CellParameters& cell, std::string_view source) {
  const auto fail = [&](const std::string& what) -> void {
    throw SceneError(std::string(source) + ": " + what);
  };
  const TablewareDimensions& dims = cell.tableware;

  std::map<std::string, std::size_t, std::less<>> by_id;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto [it, inserted] = by_id.emplace(items[i].item.id, i);
    if (!inserted) {
      fail("items[" + std::to_string(items[i].index) + "].id: duplicate id \"" + items[i].item.id +
           "\" (first used by items[" + std::to_string(items[it->second].index) + "])");
    }
  }
  // below[i]: index of the item under i; above[j]: the item directly on j.
  std::vector<std::optional<std::size_t>> below(items.size());
  std::vector<std::optional<std::size_t>> above(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].on) continue;
    const std::string field = "items[" + std::to_string(items[i].index) + "].on";
    const auto found = by_id.find(*items[i].on);
    if (found == by_id.end()) fail(field + ": \"" + *items[i].on + "\" names no item");
    const std::size_t j = found->second;
    if (j == i) fail(field + ": \"" + *items[i].on + "\" makes a loop: the item is on itself");
    if (above[j]) {
      fail(field + ": \"" + *items[i].on + "\" already has \"" + items[*above[j]].item.id +
           "\" directly on it");
    }
    below[i] = j;
    above[j] = i;
  }
  // Every chain must end on the table; a chain that returns to its start is a loop.
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string path = items[i].item.id;
    std::size_t current = i;
    for (std::size_t steps = 0; below[current]; ++steps) {
      current = *below[current];
      path += " -> " + items[current].item.id;
      if (current == i || steps > items.size()) {
        fail("items[" + std::to_string(items[i].index) + "].on: \"" + *items[i].on +
             "\" makes a loop: " + path);
      }
    }
  }
  std::vector<Stack> stacks;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (below[i]) continue;
    Stack s;
    for (std::optional<std::size_t> k = i; k; k = above[*k]) {
      const ParsedItem& p = items[*k];
      if (!s.items.empty()) {
        const Item& support = s.items.back();
        if (stackingRadius(p.item, dims) > stackingRadius(support, dims)) {
          fail(label(p) + ".on: unstable stack: a " + std::string(toString(p.item.kind)) +
               " (radius " + formatMetres(stackingRadius(p.item, dims)) + ") cannot stand on the " +
               std::string(toString(support.kind)) + " \"" + support.id + "\" (radius " +
               formatMetres(stackingRadius(support, dims)) + ")");
        }
        const double offset = distance(p.item.centre(), support.centre());
        const double allowed = stackingRadius(support, dims);
        if (offset > allowed) {
          fail(label(p) + ".x/y: unstable stack: its centre is " + formatMetres(offset) +
               " from the centre of \"" + support.id + "\" it stands on, beyond " +
               formatMetres(allowed));
        }
      }
      s.items.push_back(p.item);
    }
    stacks.push_back(std::move(s));
  }
  for (const ParsedItem& p : items) {
    const double margin = tableMargin(itemFootprint(p.item, dims), table);
    if (margin < -1e-9) {
      fail(label(p) + ".x/y: item outside the table: at (" + formatFixed(p.item.x, 3) + ", " +
           formatFixed(p.item.y, 3) + ") its footprint reaches " + formatMetres(-margin) +
           " past the edge of the " + formatFixed(table.x, 2) + " x " + formatFixed(table.y, 2) +
           " m table");
    }
  }
  TableState state(table, std::move(stacks), dims);
  if (const auto overlap = findOverlap(state, dims)) {
    const Item& a = state.item(overlap->first);
    const Item& b = state.item(overlap->second);
    const auto index_of = [&](const Item& it) { return items[by_id.find(it.id)->second].index; };
    const double depth = -gap(itemFootprint(a, dims), itemFootprint(b, dims));
    fail("items[" + std::to_string(index_of(a)) + "] (\"" + a.id + "\") and items[" +
         std::to_string(index_of(b)) + "] (\"" + b.id + "\") overlap by " + formatMetres(depth) +
         " but neither is on the other (set \"on\" to stack them)");
  }
  return state;
}

}  // namespace busboy
