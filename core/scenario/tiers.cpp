#include "scenario/tiers.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "common/check.h"
#include "common/rng.h"
#include "model/stack_geometry.h"
#include "scenario/banquet.h"

namespace busboy {
namespace {

constexpr std::array kTiers{Tier::Cups0, Tier::Bowls0, Tier::Utensils0, Tier::One, Tier::Two};
constexpr int kSamplesPerItem = 2000;
constexpr int kSceneRestarts = 100;

// Half extents of an item's footprint along x and y.
Vec2 halfExtents(const Item& item, const TablewareDimensions& dims) {
  if (isDish(item.kind)) {
    const double r = dishDimensions(item, dims).rim_radius;
    return {r, r};
  }
  const Vec2 axis = stableDirection(item.theta);
  const double c = std::abs(axis.x);
  const double s = std::abs(axis.y);
  const double half_l = 0.5 * dims.utensil.length;
  const double half_w = 0.5 * dims.utensil.width;
  return {c * half_l + s * half_w, s * half_l + c * half_w};
}

// Whether `stack` fits on the table among `others` (skipping index `skip`).
bool fits(const Stack& stack, const std::vector<Stack>& others, std::size_t skip,
          const TableSize& table, const CellParameters& cell) {
  const auto prints = stackFootprints(stack, cell.tableware);
  for (const Footprint& f : prints) {
    if (tableMargin(f, table) < 0.0) return false;
  }
  for (std::size_t i = 0; i < others.size(); ++i) {
    if (i == skip) continue;
    for (const Footprint& f : stackFootprints(others[i], cell.tableware)) {
      for (const Footprint& g : prints) {
        if (overlaps(f, g)) return false;
      }
    }
  }
  return true;
}

bool acceptableStack(const Stack& stack, const TierSpec& spec, const CellParameters& cell) {
  if (static_cast<int>(stack.size()) > spec.max_stack_height) return false;
  if (firstUnstableLevel(stack, cell.tableware)) return false;
  return lipSpread(stack, 0, cell.tableware) <= cell.gripper.jaw_height;
}

// Tries to merge `item` into stacks[target]: on top, concentric with the top item, or under
// the stack, which then centres on the new item. Returns the merged stack on success.
std::optional<Stack> mergeInto(const Item& item, const std::vector<Stack>& stacks,
                               std::size_t target, const TableSize& table, const TierSpec& spec,
                               const CellParameters& cell) {
  const Stack& existing = stacks[target];
  {
    Stack on_top = existing;
    Item placed = item;
    placed.x = existing.top().x;
    placed.y = existing.top().y;
    on_top.items.push_back(placed);
    if (acceptableStack(on_top, spec, cell) && fits(on_top, stacks, target, table, cell)) {
      return on_top;
    }
  }
  Stack underneath{{item}};
  const Vec2 delta = item.centre() - existing.bottom().centre();
  for (Item moved : existing.items) {
    moved.x += delta.x;
    moved.y += delta.y;
    underneath.items.push_back(moved);
  }
  if (acceptableStack(underneath, spec, cell) && fits(underneath, stacks, target, table, cell)) {
    return underneath;
  }
  return std::nullopt;
}

// A dish of `kind` of one of the catalogue's models, each equally likely. A catalogue of one model
// per kind draws nothing, so the design's scenes stay what they were.
Item makeDish(Kind kind, int number, const TablewareDimensions& dims, Rng& rng) {
  Item dish{std::string(toString(kind)) + "-" + std::to_string(number), kind};
  const std::size_t models = dishModels(kind, dims).size();
  if (models > 1) dish.model = static_cast<int>(rng.below(models));
  return dish;
}

std::vector<Item> makeItems(const TierSpec& spec, const TablewareDimensions& dims, Rng& rng) {
  std::vector<Item> items;
  for (int i = 1; i <= spec.cups; ++i) items.push_back(makeDish(Kind::Cup, i, dims, rng));
  for (int i = 1; i <= spec.bowls; ++i) items.push_back(makeDish(Kind::Bowl, i, dims, rng));
  int forks = 0;
  int spoons = 0;
  for (int i = 0; i < spec.utensils; ++i) {
    const bool fork = rng.below(2) == 0;
    Item u;
    u.kind = Kind::Utensil;
    u.variant = fork ? UtensilVariant::Fork : UtensilVariant::Spoon;
    u.id = fork ? "fork-" + std::to_string(++forks) : "spoon-" + std::to_string(++spoons);
    items.push_back(u);
  }
  // Fisher-Yates with the project's own integer mapping.
  for (std::size_t i = items.size(); i > 1; --i) {
    std::swap(items[i - 1], items[rng.below(i)]);
  }
  return items;
}

std::optional<std::vector<Stack>> tryGenerate(const TierSpec& spec, Rng& rng,
                                              const CellParameters& cell) {
  const TableSize& table = cell.table;
  std::vector<Stack> stacks;
  int intersections = 0;
  for (Item item : makeItems(spec, cell.tableware, rng)) {
    bool placed = false;
    for (int attempt = 0; attempt < kSamplesPerItem && !placed; ++attempt) {
      if (item.kind == Kind::Utensil) item.theta = rng.uniform01() * std::numbers::pi;
      const Vec2 half = halfExtents(item, cell.tableware);
      item.x = -0.5 * table.x + half.x + rng.uniform01() * (table.x - 2.0 * half.x);
      item.y = -0.5 * table.y + half.y + rng.uniform01() * (table.y - 2.0 * half.y);
      const Footprint print = itemFootprint(item, cell.tableware);
      std::vector<std::size_t> hits;
      for (std::size_t i = 0; i < stacks.size(); ++i) {
        for (const Footprint& f : stackFootprints(stacks[i], cell.tableware)) {
          if (overlaps(f, print)) {
            hits.push_back(i);
            break;
          }
        }
      }
      if (hits.empty()) {
        stacks.push_back(Stack{{item}});
        placed = true;
      } else if (hits.size() == 1 && intersections < spec.max_intersections) {
        if (auto merged = mergeInto(item, stacks, hits[0], table, spec, cell)) {
          stacks[hits[0]] = std::move(*merged);
          ++intersections;
          placed = true;
        }
      }
    }
    if (!placed) return std::nullopt;
  }
  return stacks;
}

}  // namespace

std::string_view toString(Tier tier) {
  switch (tier) {
    case Tier::Cups0: return "0-cups";
    case Tier::Bowls0: return "0-bowls";
    case Tier::Utensils0: return "0-utensils";
    case Tier::One: return "1";
    case Tier::Two: return "2";
    case Tier::Banquet: return "banquet";
  }
  return "unknown";
}

std::optional<Tier> parseTier(std::string_view name) {
  for (const Tier t : kTiers) {
    if (toString(t) == name) return t;
  }
  if (name == toString(Tier::Banquet)) return Tier::Banquet;
  return std::nullopt;
}

std::span<const Tier> allTiers() { return kTiers; }

TierSpec tierSpec(Tier tier) {
  switch (tier) {
    case Tier::Cups0: return {6, 0, 0, 0, 1};
    case Tier::Bowls0: return {0, 6, 0, 0, 1};
    case Tier::Utensils0: return {0, 0, 6, 0, 1};
    case Tier::One: return {4, 4, 4, 0, 1};
    case Tier::Two: return {4, 4, 4, 4, 3};
    case Tier::Banquet: return banquetSpec();
  }
  return {};
}

TableState generateScene(Tier tier, std::uint64_t seed, const CellParameters& cell) {
  if (tier == Tier::Banquet) return generateBanquet(seed, cell);
  return generateScene(tierSpec(tier), seed, cell);
}

TableState generateScene(const TierSpec& spec, std::uint64_t seed, const CellParameters& cell) {
  BUSBOY_CHECK(spec.cups >= 0 && spec.bowls >= 0 && spec.utensils >= 0,
               "item counts must not be negative");
  Rng rng(seed);
  for (int restart = 0; restart < kSceneRestarts; ++restart) {
    if (auto stacks = tryGenerate(spec, rng, cell)) {
      return TableState(cell.table, std::move(*stacks), cell.tableware);
    }
  }
  throw std::invalid_argument(
      "cannot place " + std::to_string(spec.cups + spec.bowls + spec.utensils) +
      " items on the table without overlap after " + std::to_string(kSceneRestarts) + " attempts");
}

}  // namespace busboy
