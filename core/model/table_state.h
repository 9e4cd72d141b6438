// The state of the table: stacks of tableware, each an ordered bottom-to-top list of items.
// A single item on the table is a stack of one. The class keeps its invariants always:
// stacks are non-empty, ids are unique, and every stack is stable (the paper's
// r_0 >= r_1 >= ... >= r_s on stackingRadius()).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "model/cell_parameters.h"
#include "model/footprint.h"
#include "model/tableware.h"

namespace busboy {

struct Stack {
  std::vector<Item> items;  // items[0] stands on the table

  const Item& bottom() const { return items.front(); }
  const Item& top() const { return items.back(); }
  std::size_t size() const { return items.size(); }
  friend bool operator==(const Stack&, const Stack&) = default;
};

struct ItemLocation {
  std::size_t stack = 0;  // index into TableState::stacks()
  std::size_t level = 0;  // 0 is the bottom of that stack
  friend bool operator==(const ItemLocation&, const ItemLocation&) = default;
};

// Why a stack is unstable, or nullopt: the first upper item whose stacking radius exceeds the
// one below. Used by the class invariant and by the scene-file validation.
std::optional<std::size_t> firstUnstableLevel(const Stack& stack, const TablewareDimensions& dims);

// The stacking radius (m) of every model of the catalogue: what a table state's stability
// invariant needs of it, held by value and without allocation since states are copied often.
class StackingRadii {
 public:
  explicit StackingRadii(const TablewareDimensions& dims);
  // stackingRadius(item, dims); an InternalError naming the item for a model the catalogue lacks.
  double of(const Item& item) const;

 private:
  std::array<double, kMaxDishModels> cups_{};
  std::array<double, kMaxDishModels> bowls_{};
  int cup_models_ = 0;
  int bowl_models_ = 0;
  double utensil_ = 0.0;
};

class TableState {
 public:
  explicit TableState(TableSize table = {}, std::vector<Stack> stacks = {},
                      const TablewareDimensions& dims = defaultCell().tableware);
  // The same table and catalogue as `like`, with other stacks.
  TableState(const TableState& like, std::vector<Stack> stacks);
  TableState(const TableState&) = default;
  TableState& operator=(const TableState&) = default;
  TableState(TableState&&) noexcept = default;
  TableState& operator=(TableState&&) noexcept = default;
  ~TableState() = default;

  const TableSize& table() const { return table_; }
  const std::vector<Stack>& stacks() const { return stacks_; }
  const Stack& stack(std::size_t index) const;
  const Item& item(ItemLocation location) const;
  std::size_t itemCount() const;
  bool empty() const { return stacks_.empty(); }

  std::optional<ItemLocation> locate(std::string_view id) const;
  // Every item, stack by stack, bottom to top.
  std::vector<Item> allItems() const;

  // Removes the item at `location` and everything above it; returns them bottom to top.
  // A stack left empty disappears, so stack indices after it shift down by one.
  std::vector<Item> takeFrom(ItemLocation location);
  // Puts items (bottom to top) onto the top of a stack; the result must stay stable.
  void placeOnTop(std::size_t stack_index, std::vector<Item> items);
  // A new stack on the table; returns its index.
  std::size_t addStack(std::vector<Item> items);
  // Translates every item of a stack.
  void moveStack(std::size_t stack_index, Vec2 delta);
  // Replaces a stack in place (same index); the new one must keep the invariants.
  void replaceStack(std::size_t stack_index, Stack stack);
  // The items of `moved` and above, stacked onto stack `onto` as `merged` (its items, then
  // those, by id in that order, placed where the stacking put them): `merged` replaces `onto`
  // and the items leave their stack, which disappears when left empty (as takeFrom). What a
  // planner does thousands of times per decision: no id can repeat, so none is looked up.
  void restack(ItemLocation moved, std::size_t onto, Stack merged);

  // Same table and the same stacks; the dimensions are not compared.
  friend bool operator==(const TableState& a, const TableState& b) {
    return a.table_ == b.table_ && a.stacks_ == b.stacks_;
  }

 private:
  void checkStack(const Stack& stack) const;
  void checkUniqueIds() const;
  // Throws, changing nothing, when an id of `items` is already on the table or repeated.
  void checkNewIds(const std::vector<Item>& items) const;

  TableSize table_;
  std::vector<Stack> stacks_;
  StackingRadii radii_;
};

// The first pair of items in different stacks whose footprints overlap, or nullopt.
std::optional<std::pair<ItemLocation, ItemLocation>> findOverlap(const TableState& state,
                                                                 const TablewareDimensions& dims);
// The footprints of every item of a stack.
std::vector<Footprint> stackFootprints(const Stack& stack, const TablewareDimensions& dims);
// Smallest gap between any footprint of `a` and any of `b` (see gap()).
double stackGap(const std::vector<Footprint>& a, const std::vector<Footprint>& b);

}  // namespace busboy
