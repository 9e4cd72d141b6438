// Tests of contactAlong (model/footprint.h): where a translated footprint first comes within a
// distance of another, in closed form, against the gap at the answer and along the way.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/rng.h"
#include "model/footprint.h"
#include "model/vec.h"
#include "model_test_items.h"

namespace busboy {
namespace {

constexpr double kContactEps = 1e-12;
constexpr double kWithin = 0.005;
constexpr double kNever = std::numeric_limits<double>::infinity();

Footprint shifted(Footprint f, Vec2 by) {
  for (Vec2& p : f.hull) p = p + by;
  return f;
}

TEST(ContactAlong, ADiscTowardADiscStopsAtTheDistanceOnTheCentreLine) {
  const Footprint a = itemFootprint(test::makeCup("a", 0.0, 0.0), test::dims());   // rim 0.045 m
  const Footprint b = itemFootprint(test::makeBowl("b", 0.3, 0.0), test::dims());  // rim 0.085 m
  const Vec2 path{0.3, 0.0};
  const double lambda = contactAlong(a, b, path, kWithin);
  EXPECT_NEAR(lambda, (0.3 - 0.045 - 0.085 - kWithin) / 0.3, kContactEps);
  EXPECT_NEAR(gap(shifted(a, lambda * path), b), kWithin, kContactEps);
}

TEST(ContactAlong, IsZeroWhenAlreadyWithinAndNeverWhenMovingAwayOrPast) {
  const Footprint a = itemFootprint(test::makeCup("a", 0.0, 0.0), test::dims());
  const Footprint near =
      itemFootprint(test::makeCup("b", 0.092, 0.0), test::dims());  // 0.002 m apart
  EXPECT_EQ(contactAlong(a, near, {0.1, 0.0}, kWithin), 0.0);
  EXPECT_EQ(contactAlong(a, near, {-0.1, 0.0}, kWithin), 0.0);
  const Footprint far = itemFootprint(test::makeCup("c", 0.3, 0.0), test::dims());
  EXPECT_EQ(contactAlong(a, far, {-0.3, 0.0}, kWithin), kNever);
  // Passing 0.2 m beside it, further than both rims and the distance.
  EXPECT_EQ(contactAlong(a, far, {0.0, 0.2}, kWithin), kNever);
  EXPECT_EQ(contactAlong(a, far, {0.0, 0.0}, kWithin), kNever);
  // Overlapping footprints are within any distance.
  const Footprint inside = itemFootprint(test::makeBowl("d", 0.01, 0.0), test::dims());
  EXPECT_EQ(contactAlong(a, inside, {0.1, 0.0}, kWithin), 0.0);
}

TEST(ContactAlong, AUtensilEndMeetsTheSideOfACrossingOne) {
  // A fork along x at the origin moves +x toward a fork along y 0.3 m away: its end (0.085 m
  // from its centre) meets the other's side (0.009 m from its centre).
  const Footprint a = itemFootprint(test::makeUtensil("a", 0.0, 0.0, 0.0), test::dims());
  const Footprint b =
      itemFootprint(test::makeUtensil("b", 0.3, 0.0, std::numbers::pi / 2), test::dims());
  const Vec2 path{0.3, 0.0};
  const double lambda = contactAlong(a, b, path, kWithin);
  EXPECT_NEAR(lambda, (0.3 - 0.085 - 0.009 - kWithin) / 0.3, kContactEps);
  EXPECT_NEAR(gap(shifted(a, lambda * path), b), kWithin, kContactEps);
}

TEST(ContactAlong, ACornerFirstMeetsADiscWhereTheGapIsTheDistance) {
  // A slanted fork slides past a cup so that one corner leads: the contact is a corner's, in
  // the rounded part of the Minkowski difference, not on an edge's band.
  const Footprint a = itemFootprint(test::makeUtensil("a", 0.0, 0.0, 0.6), test::dims());
  const Footprint b = itemFootprint(test::makeCup("b", 0.25, 0.09), test::dims());
  const Vec2 path{0.3, 0.0};
  const double lambda = contactAlong(a, b, path, kWithin);
  ASSERT_LT(lambda, 1.0);
  EXPECT_NEAR(gap(shifted(a, lambda * path), b), kWithin, kContactEps);
  EXPECT_GT(gap(shifted(a, (lambda - 1e-6) * path), b), kWithin);
}

TEST(ContactAlong, RefusesANegativeDistanceAndSaysWhich) {
  const Footprint a = itemFootprint(test::makeCup("a"), test::dims());
  try {
    static_cast<void>(contactAlong(a, a, {0.1, 0.0}, -0.001));
    FAIL() << "a negative distance was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 0 m, not -0.001"), std::string::npos)
        << e.what();
  }
}

// Random discs and rectangles, random paths: the answer is where the gap first falls to the
// distance, checked against the gap itself at the answer and at 400 points before (and, when
// there is no contact, along twice the path).
TEST(ContactAlong, IsWhereTheGapFirstFallsToTheDistanceOnRandomPairs) {
  Rng rng(20261224);
  int contacts = 0;
  int misses = 0;
  const auto random_print = [&](const std::string& id) {
    const double x = rng.uniform(-0.3, 0.3);
    const double y = rng.uniform(-0.3, 0.3);
    const double u = rng.uniform01();
    if (u < 0.3) return itemFootprint(test::makeCup(id, x, y), test::dims());
    if (u < 0.5) return itemFootprint(test::makeBowl(id, x, y), test::dims());
    return itemFootprint(test::makeUtensil(id, x, y, rng.uniform(0.0, std::numbers::pi)),
                         test::dims());
  };
  for (int n = 0; n < 2000; ++n) {
    const Footprint a = random_print("a");
    const Footprint b = random_print("b");
    const Vec2 path{rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)};
    const double within = rng.uniform(0.0, 0.02);
    const double lambda = contactAlong(a, b, path, within);
    if (lambda == 0.0) {
      ASSERT_LE(gap(a, b), within + 1e-12) << "pair " << n;
      continue;
    }
    const double reach = std::isfinite(lambda) ? lambda : 2.0;
    for (int s = 0; s < 400; ++s) {
      const double before = reach * s / 400.0;
      ASSERT_GT(gap(shifted(a, before * path), b), within - 1e-12)
          << "pair " << n << " is within reach at " << before << ", before " << lambda;
    }
    if (!std::isfinite(lambda)) {
      ++misses;
      continue;
    }
    ++contacts;
    ASSERT_NEAR(gap(shifted(a, lambda * path), b), within, 1e-12) << "pair " << n;
  }
  // The draw gives both kinds of answer often.
  EXPECT_GT(contacts, 200);
  EXPECT_GT(misses, 200);
}

}  // namespace
}  // namespace busboy
