// StackSetMap, the candidate builder's map from a set of stacks to what it knows of the set.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "planning/stack_set_map.h"

namespace busboy {
namespace {

TEST(StackSetMap, FindsWhatWasPutInAndNothingElse) {
  StackSetMap<double> map;
  EXPECT_EQ(map.find(0), nullptr);
  EXPECT_EQ(map.size(), 0u);
  const auto [value, made] = map.emplace(0b101, 2.5);
  EXPECT_TRUE(made);
  EXPECT_DOUBLE_EQ(*value, 2.5);
  ASSERT_NE(map.find(0b101), nullptr);
  EXPECT_DOUBLE_EQ(*map.find(0b101), 2.5);
  EXPECT_EQ(map.find(0b100), nullptr);
  EXPECT_EQ(map.find(0), nullptr);
  // A second emplace keeps the first value and says so.
  const auto [again, made_again] = map.emplace(0b101, 9.0);
  EXPECT_FALSE(made_again);
  EXPECT_DOUBLE_EQ(*again, 2.5);
  *again = 3.0;
  EXPECT_DOUBLE_EQ(*map.find(0b101), 3.0);
  EXPECT_EQ(map.size(), 1u);
}

// Keys that share their low bits, the empty set and the set of all 64 stacks, enough of them to
// grow the table several times: each keeps its own value.
TEST(StackSetMap, KeepsEveryValueAsItGrows) {
  StackSetMap<std::vector<std::size_t>> map;
  std::vector<StackSet> keys{0, ~StackSet{0}};
  for (std::size_t k = 0; k < 3000; ++k) keys.push_back((StackSet{k} << 20) | 0b11);
  for (std::size_t k = 0; k < keys.size(); ++k) map.emplace(keys[k], {}).first->push_back(k);
  EXPECT_EQ(map.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::vector<std::size_t>* found = map.find(keys[k]);
    ASSERT_NE(found, nullptr) << "key " << keys[k];
    EXPECT_EQ(*found, std::vector<std::size_t>{k}) << "key " << keys[k];
  }
  EXPECT_EQ(map.find(0b111), nullptr);
}

TEST(StackSetMap, AMapMovedFromIsEmptyAndUsable) {
  StackSetMap<std::string> map;
  map.emplace(0b1, "one");
  map.emplace(0b10, "two");
  StackSetMap<std::string> moved = std::move(map);
  ASSERT_NE(moved.find(0b10), nullptr);
  EXPECT_EQ(*moved.find(0b10), "two");
  EXPECT_EQ(moved.size(), 2u);
  EXPECT_EQ(map.size(), 0u);  // NOLINT(bugprone-use-after-move): what a move leaves
  EXPECT_EQ(map.find(0b1), nullptr);
  map.emplace(0b1, "again");
  EXPECT_EQ(*map.find(0b1), "again");
  StackSetMap<std::string> copy = moved;
  copy.emplace(0b100, "four");
  EXPECT_EQ(moved.find(0b100), nullptr);
  EXPECT_EQ(copy.size(), 3u);
}

}  // namespace
}  // namespace busboy
