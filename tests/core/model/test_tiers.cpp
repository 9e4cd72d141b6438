// Tests of the paper's tier generators (scenario/tiers.h) over many seeds: item counts, table
// bounds, overlaps, stack shapes, determinism, names, and survival of a scene-file round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "common/check.h"
#include "model/scene_file.h"
#include "model/stack_geometry.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

constexpr std::uint64_t kSeeds = 300;
const CellParameters& cell() { return defaultCell(); }

struct KindCounts {
  int cups = 0;
  int bowls = 0;
  int utensils = 0;
  int forks = 0;
  int spoons = 0;
};

KindCounts countKinds(const TableState& state) {
  KindCounts c;
  for (const Item& it : state.allItems()) {
    switch (it.kind) {
      case Kind::Cup: ++c.cups; break;
      case Kind::Bowl: ++c.bowls; break;
      case Kind::Utensil:
        ++c.utensils;
        c.forks += it.variant == UtensilVariant::Fork ? 1 : 0;
        c.spoons += it.variant == UtensilVariant::Spoon ? 1 : 0;
        break;
    }
  }
  return c;
}

// The checks every tier's scene must pass; the per-tier ones are in the tests below.
void checkCommon(const TableState& state, const TierSpec& spec) {
  const KindCounts c = countKinds(state);
  EXPECT_EQ(c.cups, spec.cups);
  EXPECT_EQ(c.bowls, spec.bowls);
  EXPECT_EQ(c.utensils, spec.utensils);
  EXPECT_EQ(c.forks + c.spoons, c.utensils);
  EXPECT_EQ(state.table(), cell().table);

  std::set<std::string> ids;
  for (const Item& it : state.allItems()) {
    EXPECT_TRUE(ids.insert(it.id).second) << "duplicate id " << it.id;
    EXPECT_GE(tableMargin(itemFootprint(it, cell().tableware), state.table()), 0.0) << it.id;
    if (isDish(it.kind)) {
      EXPECT_EQ(it.variant, UtensilVariant::None) << it.id;
      EXPECT_EQ(it.theta, 0.0) << it.id;
    } else {
      EXPECT_GE(it.theta, 0.0) << it.id;
      EXPECT_LT(it.theta, 3.141592653589794) << it.id;
    }
  }
  EXPECT_EQ(findOverlap(state, cell().tableware), std::nullopt);
  for (const Stack& s : state.stacks()) {
    EXPECT_LE(static_cast<int>(s.size()), spec.max_stack_height);
    EXPECT_EQ(firstUnstableLevel(s, cell().tableware), std::nullopt) << s.bottom().id;
    EXPECT_LE(lipSpread(s, 0, cell().tableware), cell().gripper.jaw_height) << s.bottom().id;
    EXPECT_EQ(lowestGraspableLevel(s, cell().tableware, cell().gripper), 0u) << s.bottom().id;
  }
  const auto merges = static_cast<int>(state.itemCount() - state.stacks().size());
  EXPECT_LE(merges, spec.max_intersections);

  // A generated scene is a valid scene file and survives the round trip unchanged.
  const SceneDocument reread = parseScene(serializeScene(state), "<generated>");
  EXPECT_EQ(reread.state, state);
  EXPECT_TRUE(reread.warnings.empty());
}

TEST(TierSpec, MatchesThePaper) {
  const TierSpec cups = tierSpec(Tier::Cups0);
  EXPECT_EQ(cups.cups, 6);
  EXPECT_EQ(cups.bowls + cups.utensils, 0);
  EXPECT_EQ(tierSpec(Tier::Bowls0).bowls, 6);
  EXPECT_EQ(tierSpec(Tier::Utensils0).utensils, 6);
  for (const Tier t : {Tier::Cups0, Tier::Bowls0, Tier::Utensils0, Tier::One}) {
    EXPECT_EQ(tierSpec(t).max_intersections, 0) << toString(t);
    EXPECT_EQ(tierSpec(t).max_stack_height, 1) << toString(t);
  }
  const TierSpec two = tierSpec(Tier::Two);
  EXPECT_EQ(two.cups, 4);
  EXPECT_EQ(two.bowls, 4);
  EXPECT_EQ(two.utensils, 4);
  EXPECT_EQ(two.max_intersections, 4);
  EXPECT_EQ(two.max_stack_height, 3);
  const TierSpec one = tierSpec(Tier::One);
  EXPECT_EQ(one.cups + one.bowls + one.utensils, 12);
}

TEST(TierNames, RoundTripThroughParse) {
  ASSERT_EQ(allTiers().size(), 5u);
  const std::vector<std::string> expected{"0-cups", "0-bowls", "0-utensils", "1", "2"};
  for (std::size_t i = 0; i < allTiers().size(); ++i) {
    const Tier t = allTiers()[i];
    EXPECT_EQ(toString(t), expected[i]);
    EXPECT_EQ(parseTier(toString(t)), t);
  }
  EXPECT_EQ(parseTier("3"), std::nullopt);
  EXPECT_EQ(parseTier("0"), std::nullopt);
  EXPECT_EQ(parseTier(""), std::nullopt);
  EXPECT_EQ(parseTier("0-Cups"), std::nullopt);
  EXPECT_EQ(parseTier(" 1"), std::nullopt);
}

class EveryTier : public testing::TestWithParam<Tier> {};

TEST_P(EveryTier, ScenesAreValidOverManySeeds) {
  const Tier tier = GetParam();
  const TierSpec spec = tierSpec(tier);
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("tier " + std::string(toString(tier)) + ", seed " + std::to_string(seed));
    const TableState state = generateScene(tier, seed);
    checkCommon(state, spec);
    if (HasFailure()) break;  // one seed's report is enough
  }
}

TEST_P(EveryTier, IsDeterministicAndSeedDependent) {
  const Tier tier = GetParam();
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const TableState a = generateScene(tier, seed);
    EXPECT_EQ(a, generateScene(tier, seed)) << "seed " << seed;
    EXPECT_NE(a, generateScene(tier, seed + 1)) << "seed " << seed;
  }
  EXPECT_NE(generateScene(tier, 7), generateScene(tier, 1ULL << 40));
}

INSTANTIATE_TEST_SUITE_P(Tiers, EveryTier,
                         testing::Values(Tier::Cups0, Tier::Bowls0, Tier::Utensils0, Tier::One,
                                         Tier::Two),
                         [](const testing::TestParamInfo<Tier>& p) {
                           std::string name(toString(p.param));
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return "Tier_" + name;
                         });

TEST(TierZeroAndOne, HaveOnlySingleItemStacks) {
  for (const Tier tier : {Tier::Cups0, Tier::Bowls0, Tier::Utensils0, Tier::One}) {
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
      const TableState state = generateScene(tier, seed);
      ASSERT_EQ(state.stacks().size(), state.itemCount())
          << "tier " << toString(tier) << ", seed " << seed;
    }
  }
}

TEST(TierZeroUtensils, HasForksAndSpoons) {
  int forks = 0;
  int spoons = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const KindCounts c = countKinds(generateScene(Tier::Utensils0, seed));
    ASSERT_EQ(c.utensils, 6);
    ASSERT_EQ(c.forks + c.spoons, 6);
    forks += c.forks;
    spoons += c.spoons;
  }
  // About half and half over 1800 utensils.
  EXPECT_GT(forks, 700);
  EXPECT_GT(spoons, 700);
}

TEST(TierTwo, ProducesStacksOverManySeeds) {
  int scenes_with_stacks = 0;
  int merged_items = 0;
  std::size_t tallest = 1;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const TableState state = generateScene(Tier::Two, seed);
    const std::size_t merges = state.itemCount() - state.stacks().size();
    ASSERT_LE(merges, 4u) << "seed " << seed;
    scenes_with_stacks += merges > 0 ? 1 : 0;
    merged_items += static_cast<int>(merges);
    for (const Stack& s : state.stacks()) tallest = std::max(tallest, s.size());
  }
  // With 12 items on the table most scenes use most of the budget (about 3.7 of 4 on average).
  EXPECT_GT(scenes_with_stacks, 200);
  EXPECT_GT(merged_items, 600);
  EXPECT_EQ(tallest, 3u);
}

TEST(GenerateScene, CustomSpecs) {
  const TierSpec two_cups{2, 0, 0, 0, 1};
  const TableState state = generateScene(two_cups, 5);
  EXPECT_EQ(state.itemCount(), 2u);
  EXPECT_EQ(countKinds(state).cups, 2);
  EXPECT_TRUE(generateScene(TierSpec{}, 5).empty());
  // Generating by tier is generating by its spec.
  EXPECT_EQ(generateScene(Tier::Two, 9), generateScene(tierSpec(Tier::Two), 9));
}

TEST(GenerateScene, ImpossibleOrInvalidSpecsThrow) {
  EXPECT_THROW((void)generateScene(TierSpec{0, 40, 0, 0, 1}, 1), std::invalid_argument);
  EXPECT_THROW((void)generateScene(TierSpec{-1, 0, 0, 0, 1}, 1), InternalError);
}

}  // namespace
}  // namespace busboy
