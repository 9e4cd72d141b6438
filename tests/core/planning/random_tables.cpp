#include "random_tables.h"

#include <numbers>
#include <stdexcept>
#include <utility>

#include "scene_builders.h"

namespace busboy::test {

std::optional<TableState> randomTable(Rng& rng, const std::string& kinds, double radius) {
  const double turn = 2.0 * std::numbers::pi;
  std::vector<std::vector<Item>> stacks;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    // One draw per statement: the operands of one expression are drawn in no fixed order.
    const double r = rng.uniform(0.0, radius);
    const Vec2 at = r * direction(rng.uniform(0.0, turn));
    const double theta = rng.uniform(0.0, turn);
    const std::string id = std::string(1, kinds[k]) + std::to_string(k);
    const std::string top = id + "t";
    switch (kinds[k]) {
      case 'b': stacks.push_back({bowl(id, at.x, at.y)}); break;
      case 'c': stacks.push_back({cup(id, at.x, at.y)}); break;
      case 'f': stacks.push_back({fork(id, at.x, at.y, theta)}); break;
      case 'B': stacks.push_back({bowl(id, at.x, at.y), cup(top, at.x, at.y)}); break;
      case 'C': stacks.push_back({cup(id, at.x, at.y), fork(top, at.x, at.y, theta)}); break;
      case 'D': stacks.push_back({bowl(id, at.x, at.y), fork(top, at.x, at.y, theta)}); break;
      default:
        throw std::invalid_argument("randomTable: kind '" + std::string(1, kinds[k]) + "' in \"" +
                                    kinds + "\" is none of b, c, f, B, C, D");
    }
  }
  TableState table = test::stacks(std::move(stacks));
  if (findOverlap(table, model().cell.tableware)) return std::nullopt;
  return table;
}

std::vector<TableState> randomTables(std::uint64_t seed, std::size_t count,
                                     const std::string& kinds, double radius) {
  Rng rng(seed);
  std::vector<TableState> tables;
  while (tables.size() < count) {
    if (std::optional<TableState> table = randomTable(rng, kinds, radius))
      tables.push_back(std::move(*table));
  }
  return tables;
}

}  // namespace busboy::test
