// Tests of the project's seeded random numbers (common/rng.h): determinism, ranges, rough
// uniformity, and golden values that pin the mapping from seed to numbers and to scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/rng.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

std::vector<std::uint64_t> draw(std::uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.next());
  return out;
}

TEST(Rng, SameSeedGivesSameSequence) {
  EXPECT_EQ(draw(12345, 1000), draw(12345, 1000));
  Rng a(99);
  Rng b(99);
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(a.uniform01(), b.uniform01()) << "draw " << i;
    ASSERT_EQ(a.below(17), b.below(17)) << "draw " << i;
  }
}

TEST(Rng, DifferentSeedsGiveDifferentSequences) {
  const auto a = draw(1, 64);
  const auto b = draw(2, 64);
  const auto c = draw(0, 64);
  EXPECT_NE(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(b, c);
  int equal_positions = 0;
  for (std::size_t i = 0; i < a.size(); ++i) equal_positions += a[i] == b[i] ? 1 : 0;
  EXPECT_EQ(equal_positions, 0);
}

TEST(Rng, CopyContinuesTheSameSequence) {
  Rng a(7);
  for (int i = 0; i < 10; ++i) (void)a.next();
  Rng b = a;
  for (int i = 0; i < 50; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, BelowStaysInRange) {
  Rng rng(2024);
  const std::array<std::uint64_t, 7> bounds{
      2, 3, 7, 10, 1000, (std::uint64_t{1} << 63) + 1, std::numeric_limits<std::uint64_t>::max()};
  for (const std::uint64_t n : bounds) {
    for (int i = 0; i < 2000; ++i) ASSERT_LT(rng.below(n), n) << "n = " << n;
  }
  for (int i = 0; i < 100; ++i) EXPECT_EQ(rng.below(1), 0u);
}

TEST(Rng, BelowIsRoughlyUniform) {
  constexpr std::uint64_t kBuckets = 10;
  constexpr int kDraws = 100000;
  Rng rng(31337);
  std::array<int, kBuckets> counts{};
  for (int i = 0; i < kDraws; ++i) ++counts[rng.below(kBuckets)];
  const double expected = static_cast<double>(kDraws) / static_cast<double>(kBuckets);
  double chi2 = 0.0;
  for (const int c : counts) {
    EXPECT_GT(c, 9500);
    EXPECT_LT(c, 10500);
    const double d = static_cast<double>(c) - expected;
    chi2 += d * d / expected;
  }
  // 9 degrees of freedom: the 99.9th percentile is 27.88.
  EXPECT_LT(chi2, 27.88);
}

TEST(Rng, BelowOfANonPowerOfTwoHitsEveryValue) {
  Rng rng(5);
  std::array<bool, 7> seen{};
  for (int i = 0; i < 1000; ++i) seen[rng.below(7)] = true;
  for (std::size_t v = 0; v < seen.size(); ++v) EXPECT_TRUE(seen[v]) << "value " << v;
}

TEST(Rng, Uniform01IsInTheHalfOpenUnitInterval) {
  Rng rng(77);
  double sum = 0.0;
  double lo = 1.0;
  double hi = 0.0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_NEAR(sum / kDraws, 0.5, 0.01);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

TEST(Rng, UniformIsInTheGivenInterval) {
  Rng rng(78);
  for (int i = 0; i < 10000; ++i) {
    const double v = rng.uniform(-0.39, 0.39);
    ASSERT_GE(v, -0.39);
    ASSERT_LT(v, 0.39);
  }
}

TEST(Rng, BernoulliClampsItsProbability) {
  Rng rng(3);
  int heads = 0;
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(rng.bernoulli(-0.5));
    EXPECT_FALSE(rng.bernoulli(0.0));
    EXPECT_TRUE(rng.bernoulli(1.0));
    EXPECT_TRUE(rng.bernoulli(2.0));
    heads += rng.bernoulli(0.25) ? 1 : 0;
  }
  EXPECT_GT(heads, 200);
  EXPECT_LT(heads, 300);
}

TEST(Rng, NormalHasZeroMeanAndUnitVariance) {
  Rng rng(11);
  constexpr int kDraws = 100000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double v = rng.normal();
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(sum2 / kDraws - mean * mean, 1.0, 0.03);
  Rng shifted(11);
  EXPECT_NEAR(shifted.normal(2.0, 0.0), 2.0, 1e-15);
}

// Golden values: xoshiro256** seeded through SplitMix64, checked against an independent
// implementation of the reference algorithm. A change here changes every scene and every run.
TEST(RngGolden, FirstOutputsOfSeedOne) {
  Rng rng(1);
  EXPECT_EQ(rng.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(rng.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(rng.next(), 0x92f89756082a4514ULL);
  EXPECT_EQ(rng.next(), 0x642e1c7bc266a3a7ULL);
}

TEST(RngGolden, FirstUniformsOfSeedOne) {
  Rng rng(1);
  // (0xb3f2af6d0fc710c5 >> 11) * 2^-53, and so on: exact in binary64.
  EXPECT_EQ(rng.uniform01(), static_cast<double>(0xb3f2af6d0fc710c5ULL >> 11) * 0x1.0p-53);
  EXPECT_DOUBLE_EQ(rng.uniform01(), 0.52043661993885693);
  EXPECT_DOUBLE_EQ(rng.uniform01(), 0.5741057000197225);
}

struct GoldenItem {
  const char* id;
  double x;
  double y;
  double theta;
};

TEST(RngGolden, TierOneSceneOfSeed42) {
  // Computed once with this implementation; the tolerance only absorbs last-bit differences of
  // cos/sin between maths libraries, never a change in the seed-to-number mapping.
  const std::array<GoldenItem, 12> expected{{
      {"cup-1", 0.26065938843873132, 0.060716002146726844, 0.0},
      {"fork-2", 0.12869409707253937, 0.10753298653990123, 2.6747208317736342},
      {"bowl-4", -0.24835536186447188, -0.14122996355057232, 0.0},
      {"cup-3", -0.044024522243770292, 0.053047633846238507, 0.0},
      {"cup-4", -0.12834766079039425, -0.0056202869614758733, 0.0},
      {"cup-2", -0.069695665232179238, 0.15034340144232422, 0.0},
      {"spoon-1", -0.18634932106080432, -0.038377805558195283, 1.9950896284260788},
      {"fork-1", 0.25399102568468096, 0.19823410421954568, 1.9563681323605704},
      {"bowl-3", 0.17359864475035841, -0.20027535340833102, 0.0},
      {"spoon-2", 0.35190654756260664, 0.016159483023537646, 1.4726156657019511},
      {"bowl-2", 0.0098755095808303883, -0.069990697921127665, 0.0},
      {"bowl-1", -0.28557913200928126, 0.12744952726358211, 0.0},
  }};
  const TableState state = generateScene(Tier::One, 42);
  const std::vector<Item> items = state.allItems();
  ASSERT_EQ(items.size(), expected.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    SCOPED_TRACE("item " + std::to_string(i));
    EXPECT_EQ(items[i].id, expected[i].id);
    EXPECT_NEAR(items[i].x, expected[i].x, 1e-12);
    EXPECT_NEAR(items[i].y, expected[i].y, 1e-12);
    EXPECT_NEAR(items[i].theta, expected[i].theta, 1e-12);
  }
}

TEST(MixSeed, StringAndIntegerSaltsDiffer) {
  const std::uint64_t seed = 7;
  const std::uint64_t by_name = mixSeed(seed, "noise");
  const std::uint64_t by_number = mixSeed(seed, std::uint64_t{3});
  EXPECT_NE(by_name, by_number);
  EXPECT_NE(by_name, seed);
  EXPECT_NE(by_number, seed);
  EXPECT_NE(mixSeed(seed, "3"), mixSeed(seed, std::uint64_t{3}));
  EXPECT_NE(mixSeed(seed, "noise"), mixSeed(seed, "policy"));
  EXPECT_NE(mixSeed(seed, std::uint64_t{3}), mixSeed(seed, std::uint64_t{4}));
  EXPECT_NE(mixSeed(seed, "noise"), mixSeed(seed + 1, "noise"));
}

TEST(MixSeed, IsAPureFunctionOfSeedAndSalt) {
  const std::uint64_t first = mixSeed(42, "noise");
  (void)mixSeed(42, "other stream created in between");
  (void)mixSeed(42, std::uint64_t{9});
  EXPECT_EQ(mixSeed(42, "noise"), first);
  EXPECT_EQ(mixSeed(42, std::string("noise")), first);
  EXPECT_EQ(mixSeed(42, std::uint64_t{5}), mixSeed(42, std::uint64_t{5}));
  // Pinned so that recorded runs keep reproducing.
  EXPECT_EQ(mixSeed(7, "noise"), 0x92355d9941ee7dfbULL);
  EXPECT_EQ(mixSeed(7, std::uint64_t{3}), 0x83c571bef647a197ULL);
}

TEST(MixSeed, ChildStreamsDoNotRepeatTheParent) {
  const auto parent = draw(42, 8);
  const auto child = draw(mixSeed(42, "noise"), 8);
  EXPECT_NE(parent, child);
}

TEST(SplitMix64, AdvancesItsStateAndMatchesTheReference) {
  std::uint64_t state = 0;
  // Reference values of SplitMix64 from state 0 (Vigna's splitmix64.c).
  EXPECT_EQ(splitMix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(state, 0x9e3779b97f4a7c15ULL);
  EXPECT_EQ(splitMix64(state), 0x6e789e6aa1b965f4ULL);
}

}  // namespace
}  // namespace busboy
