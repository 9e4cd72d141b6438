#include "model/table_state.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "common/check.h"

namespace busboy {

std::optional<std::size_t> firstUnstableLevel(const Stack& stack, const TablewareDimensions& dims) {
  for (std::size_t level = 1; level < stack.items.size(); ++level) {
    if (stackingRadius(stack.items[level], dims) > stackingRadius(stack.items[level - 1], dims)) {
      return level;
    }
  }
  return std::nullopt;
}

StackingRadii::StackingRadii(const TablewareDimensions& dims)
    : cup_models_(static_cast<int>(dims.cups.size())),
      bowl_models_(static_cast<int>(dims.bowls.size())),
      utensil_(dims.utensil.width) {
  BUSBOY_CHECK(cup_models_ <= kMaxDishModels && bowl_models_ <= kMaxDishModels,
               "a catalogue lists at most " + std::to_string(kMaxDishModels) + " models of a kind");
  for (int m = 0; m < cup_models_; ++m)
    cups_[static_cast<std::size_t>(m)] = dims.cups[static_cast<std::size_t>(m)].rim_radius;
  for (int m = 0; m < bowl_models_; ++m)
    bowls_[static_cast<std::size_t>(m)] = dims.bowls[static_cast<std::size_t>(m)].rim_radius;
}

double StackingRadii::of(const Item& item) const {
  if (item.kind == Kind::Utensil) return utensil_;
  const bool cup = item.kind == Kind::Cup;
  BUSBOY_CHECK(item.model >= 0 && item.model < (cup ? cup_models_ : bowl_models_),
               "item '" + item.id + "' is " + std::string(toString(item.kind)) + " model " +
                   std::to_string(item.model) + "; the catalogue has " +
                   std::to_string(cup ? cup_models_ : bowl_models_));
  return (cup ? cups_ : bowls_)[static_cast<std::size_t>(item.model)];
}

TableState::TableState(TableSize table, std::vector<Stack> stacks, const TablewareDimensions& dims)
    : table_(table), stacks_(std::move(stacks)), radii_(dims) {
  BUSBOY_CHECK(table_.x > 0.0 && table_.y > 0.0, "the table must have a positive size");
  for (const Stack& s : stacks_) checkStack(s);
  checkUniqueIds();
}

TableState::TableState(const TableState& like, std::vector<Stack> stacks)
    : table_(like.table_), stacks_(std::move(stacks)), radii_(like.radii_) {
  for (const Stack& s : stacks_) checkStack(s);
  checkUniqueIds();
}

const Stack& TableState::stack(std::size_t index) const {
  BUSBOY_CHECK(index < stacks_.size(), "stack index " + std::to_string(index) + " out of range");
  return stacks_[index];
}

const Item& TableState::item(ItemLocation location) const {
  const Stack& s = stack(location.stack);
  BUSBOY_CHECK(location.level < s.items.size(),
               "level " + std::to_string(location.level) + " out of range");
  return s.items[location.level];
}

std::size_t TableState::itemCount() const {
  std::size_t n = 0;
  for (const Stack& s : stacks_) n += s.items.size();
  return n;
}

std::optional<ItemLocation> TableState::locate(std::string_view id) const {
  for (std::size_t i = 0; i < stacks_.size(); ++i) {
    for (std::size_t level = 0; level < stacks_[i].items.size(); ++level) {
      if (stacks_[i].items[level].id == id) return ItemLocation{i, level};
    }
  }
  return std::nullopt;
}

std::vector<Item> TableState::allItems() const {
  std::vector<Item> items;
  items.reserve(itemCount());
  for (const Stack& s : stacks_) items.insert(items.end(), s.items.begin(), s.items.end());
  return items;
}

std::vector<Item> TableState::takeFrom(ItemLocation location) {
  (void)item(location);  // range check
  Stack& s = stacks_[location.stack];
  const auto first = s.items.begin() + static_cast<std::ptrdiff_t>(location.level);
  std::vector<Item> taken(first, s.items.end());
  s.items.erase(first, s.items.end());
  if (s.items.empty()) stacks_.erase(stacks_.begin() + static_cast<std::ptrdiff_t>(location.stack));
  return taken;
}

void TableState::placeOnTop(std::size_t stack_index, std::vector<Item> items) {
  BUSBOY_CHECK(stack_index < stacks_.size(), "placeOnTop: no stack " + std::to_string(stack_index));
  BUSBOY_CHECK(!items.empty(), "placeOnTop: nothing to place");
  Stack candidate = stacks_[stack_index];
  candidate.items.insert(candidate.items.end(), items.begin(), items.end());
  checkStack(candidate);
  checkNewIds(items);
  stacks_[stack_index] = std::move(candidate);
}

std::size_t TableState::addStack(std::vector<Item> items) {
  Stack s{std::move(items)};
  checkStack(s);
  checkNewIds(s.items);
  stacks_.push_back(std::move(s));
  return stacks_.size() - 1;
}

void TableState::moveStack(std::size_t stack_index, Vec2 delta) {
  BUSBOY_CHECK(stack_index < stacks_.size(), "moveStack: no stack " + std::to_string(stack_index));
  for (Item& it : stacks_[stack_index].items) {
    it.x += delta.x;
    it.y += delta.y;
  }
}

void TableState::replaceStack(std::size_t stack_index, Stack stack) {
  BUSBOY_CHECK(stack_index < stacks_.size(),
               "replaceStack: no stack " + std::to_string(stack_index));
  checkStack(stack);
  Stack old = std::move(stacks_[stack_index]);
  stacks_[stack_index] = Stack{};
  try {
    checkNewIds(stack.items);
  } catch (...) {
    stacks_[stack_index] = std::move(old);
    throw;
  }
  stacks_[stack_index] = std::move(stack);
}

void TableState::checkStack(const Stack& s) const {
  BUSBOY_CHECK(!s.items.empty(), "a stack must hold at least one item");
  for (const Item& it : s.items) {
    BUSBOY_CHECK(!it.id.empty(), "every item needs an id");
    BUSBOY_CHECK((it.kind == Kind::Utensil) == (it.variant != UtensilVariant::None),
                 "item '" + it.id + "': utensils and only utensils have a variant");
    BUSBOY_CHECK(std::isfinite(it.x) && std::isfinite(it.y) && std::isfinite(it.theta),
                 "item '" + it.id + "' has a non-finite pose");
  }
  std::optional<std::size_t> unstable;
  for (std::size_t level = 1; level < s.items.size() && !unstable; ++level) {
    if (radii_.of(s.items[level]) > radii_.of(s.items[level - 1])) unstable = level;
  }
  BUSBOY_CHECK(!unstable, "stack with '" + s.items.front().id + "' at the bottom is unstable at '" +
                              (unstable ? s.items[*unstable].id : std::string()) + "'");
}

void TableState::restack(ItemLocation moved, std::size_t onto, Stack merged) {
  (void)item(moved);  // range check
  BUSBOY_CHECK(onto < stacks_.size() && onto != moved.stack,
               "restack: no other stack " + std::to_string(onto));
  const std::vector<Item>& below = stacks_[onto].items;
  const std::vector<Item>& source = stacks_[moved.stack].items;
  const std::size_t part = source.size() - moved.level;
  BUSBOY_CHECK(merged.items.size() == below.size() + part,
               "restack: " + std::to_string(merged.items.size()) + " items for " +
                   std::to_string(below.size()) + " and " + std::to_string(part));
  for (std::size_t k = 0; k < merged.items.size(); ++k) {
    const Item& was = k < below.size() ? below[k] : source[moved.level + k - below.size()];
    BUSBOY_CHECK(merged.items[k].id == was.id,
                 "restack: item '" + merged.items[k].id + "' where '" + was.id + "' belongs");
  }
  checkStack(merged);
  stacks_[onto] = std::move(merged);
  Stack& from = stacks_[moved.stack];
  from.items.erase(from.items.begin() + static_cast<std::ptrdiff_t>(moved.level), from.items.end());
  if (from.items.empty()) stacks_.erase(stacks_.begin() + static_cast<std::ptrdiff_t>(moved.stack));
}

void TableState::checkNewIds(const std::vector<Item>& items) const {
  for (std::size_t k = 0; k < items.size(); ++k) {
    const bool repeated = std::any_of(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(k),
                                      [&](const Item& before) { return before.id == items[k].id; });
    BUSBOY_CHECK(!repeated && !locate(items[k].id), "duplicate item id '" + items[k].id + "'");
  }
}

// Sorted views rather than a set: the planner makes thousands of states from a valid one, and
// one allocation checks each.
void TableState::checkUniqueIds() const {
  std::vector<std::string_view> ids;
  ids.reserve(itemCount());
  for (const Stack& s : stacks_) {
    for (const Item& it : s.items) ids.emplace_back(it.id);
  }
  std::sort(ids.begin(), ids.end());
  const auto twice = std::adjacent_find(ids.begin(), ids.end());
  BUSBOY_CHECK(twice == ids.end(),
               "duplicate item id '" + std::string(twice == ids.end() ? "" : *twice) + "'");
}

std::vector<Footprint> stackFootprints(const Stack& s, const TablewareDimensions& dims) {
  std::vector<Footprint> out;
  out.reserve(s.items.size());
  for (const Item& it : s.items) out.push_back(itemFootprint(it, dims));
  return out;
}

double stackGap(const std::vector<Footprint>& a, const std::vector<Footprint>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Footprint& fa : a)
    for (const Footprint& fb : b) best = std::min(best, gap(fa, fb));
  return best;
}

std::optional<std::pair<ItemLocation, ItemLocation>> findOverlap(const TableState& state,
                                                                 const TablewareDimensions& dims) {
  const auto& stacks = state.stacks();
  std::vector<std::vector<Footprint>> prints;
  prints.reserve(stacks.size());
  for (const Stack& s : stacks) prints.push_back(stackFootprints(s, dims));
  for (std::size_t i = 0; i < stacks.size(); ++i) {
    for (std::size_t j = i + 1; j < stacks.size(); ++j) {
      for (std::size_t li = 0; li < prints[i].size(); ++li) {
        for (std::size_t lj = 0; lj < prints[j].size(); ++lj) {
          if (overlaps(prints[i][li], prints[j][lj])) {
            return std::pair{ItemLocation{i, li}, ItemLocation{j, lj}};
          }
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace busboy
