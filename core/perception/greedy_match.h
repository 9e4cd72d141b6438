// One-to-one matching of two lists, cheapest pairs first: what the tracker and the detection
// score both do with items. Ties go by index, so the result never depends on a sort's stability.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace busboy {

// cost(i, j): the cost of pairing a[i] with b[j], or nullopt where they may not pair. Returns,
// for each i < count_a, the j it was paired with.
template <typename Cost>
std::vector<std::optional<std::size_t>> greedyMatch(std::size_t count_a, std::size_t count_b,
                                                    Cost&& cost) {
  struct Pair {
    double cost;
    std::size_t i;
    std::size_t j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < count_a; ++i) {
    for (std::size_t j = 0; j < count_b; ++j) {
      if (const std::optional<double> c = cost(i, j)) pairs.push_back({*c, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.cost < y.cost || (x.cost == y.cost && (x.i < y.i || (x.i == y.i && x.j < y.j)));
  });
  std::vector<std::optional<std::size_t>> match(count_a);
  std::vector<bool> used(count_b, false);
  for (const Pair& p : pairs) {
    if (match[p.i] || used[p.j]) continue;
    match[p.i] = p.j;
    used[p.j] = true;
  }
  return match;
}

}  // namespace busboy
