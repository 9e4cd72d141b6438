// The banquet scene generator: 60 items on a 2.4 x 0.9 m table, reproducible, valid.
#include "scenario/banquet.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "model/stack_geometry.h"

namespace busboy {
namespace {

TEST(BanquetScene, SixtyValidItemsOnTheBanquetTable) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TableState scene = generateBanquet(seed);
    EXPECT_EQ(scene.itemCount(), 60U);
    EXPECT_EQ(scene.table(), (TableSize{2.4, 0.9}));
    EXPECT_FALSE(findOverlap(scene, defaultCell().tableware).has_value()) << "seed " << seed;
    for (const Stack& s : scene.stacks()) {
      EXPECT_LE(s.size(), 3U);
      EXPECT_LE(lipSpread(s, 0, defaultCell().tableware), defaultCell().gripper.jaw_height);
      for (const Footprint& f : stackFootprints(s, defaultCell().tableware))
        EXPECT_GE(tableMargin(f, scene.table()), 0.0);
    }
    EXPECT_EQ(scene, generateBanquet(seed));
    EXPECT_EQ(scene, generateScene(Tier::Banquet, seed));
  }
  EXPECT_NE(generateBanquet(1), generateBanquet(2));
}

TEST(BanquetScene, IsATierByNameButNotOneOfThePapers) {
  EXPECT_EQ(parseTier("banquet"), Tier::Banquet);
  EXPECT_EQ(toString(Tier::Banquet), "banquet");
  EXPECT_EQ(std::count(allTiers().begin(), allTiers().end(), Tier::Banquet), 0);
  const TierSpec spec = tierSpec(Tier::Banquet);
  EXPECT_EQ(spec.cups + spec.bowls + spec.utensils, 60);
}

}  // namespace
}  // namespace busboy
