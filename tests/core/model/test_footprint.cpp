// Tests of footprints (model/footprint.h): discs, utensil rectangles, sweeps, gaps, table
// margins and the convex hull, plus the angle helpers of model/vec.h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "model/footprint.h"
#include "model/vec.h"
#include "model_test_items.h"

namespace busboy {
namespace {

using test::dims;

using test::makeBowl;
using test::makeCup;
using test::makeUtensil;

constexpr double kFootprintEps = 1e-12;
constexpr double kPi = std::numbers::pi;
const TableSize kTable{};

double signedArea(const std::vector<Vec2>& hull) {
  double area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) area += cross(hull[i], hull[(i + 1) % hull.size()]);
  return 0.5 * area;
}

TEST(Footprint, DishFootprintsAreRimDiscs) {
  const Footprint cup = itemFootprint(makeCup("c", 0.1, -0.05), dims());
  ASSERT_EQ(cup.hull.size(), 1u);
  EXPECT_EQ(cup.hull[0], (Vec2{0.1, -0.05}));
  EXPECT_DOUBLE_EQ(cup.radius, 0.045);
  const Footprint bowl = itemFootprint(makeBowl("b"), dims());
  ASSERT_EQ(bowl.hull.size(), 1u);
  EXPECT_DOUBLE_EQ(bowl.radius, 0.085);
}

TEST(Footprint, UtensilFootprintIsARectangleAlongTheta) {
  const Footprint f = itemFootprint(makeUtensil("u", 0.1, 0.2, 0.0), dims());
  ASSERT_EQ(f.hull.size(), 4u);
  EXPECT_EQ(f.radius, 0.0);
  EXPECT_NEAR(signedArea(f.hull), 0.17 * 0.018, kFootprintEps);  // counter-clockwise
  for (const Vec2& p : f.hull) {
    EXPECT_NEAR(std::abs(p.x - 0.1), 0.085, kFootprintEps);
    EXPECT_NEAR(std::abs(p.y - 0.2), 0.009, kFootprintEps);
  }
  const Footprint turned = itemFootprint(makeUtensil("v", 0.0, 0.0, kPi / 2), dims());
  ASSERT_EQ(turned.hull.size(), 4u);
  EXPECT_NEAR(signedArea(turned.hull), 0.17 * 0.018, kFootprintEps);
  for (const Vec2& p : turned.hull) {
    EXPECT_NEAR(std::abs(p.x), 0.009, kFootprintEps);
    EXPECT_NEAR(std::abs(p.y), 0.085, kFootprintEps);
  }
}

TEST(Gap, DiscToDiscIsCentreDistanceLessRadii) {
  const Footprint cup = discFootprint({0.0, 0.0}, 0.045);
  const Footprint bowl = discFootprint({0.2, 0.0}, 0.085);
  EXPECT_NEAR(gap(cup, bowl), 0.07, kFootprintEps);
  EXPECT_NEAR(gap(bowl, cup), 0.07, kFootprintEps);
  EXPECT_FALSE(overlaps(cup, bowl));
  const Footprint diagonal = discFootprint({0.12, 0.16}, 0.085);  // 0.2 away
  EXPECT_NEAR(gap(cup, diagonal), 0.07, kFootprintEps);
}

TEST(Gap, TouchingDiscsDoNotOverlapButCloserOnesDo) {
  const Footprint cup = discFootprint({0.0, 0.0}, 0.045);
  const Footprint touching = discFootprint({0.13, 0.0}, 0.085);
  EXPECT_NEAR(gap(cup, touching), 0.0, kFootprintEps);
  EXPECT_FALSE(overlaps(cup, touching));
  EXPECT_FALSE(overlaps(touching, cup));
  const Footprint closer = discFootprint({0.1299, 0.0}, 0.085);
  EXPECT_NEAR(gap(cup, closer), -0.0001, kFootprintEps);
  EXPECT_TRUE(overlaps(cup, closer));
  EXPECT_TRUE(overlaps(closer, cup));
}

TEST(Gap, ConcentricDiscsPenetrateByTheSumOfRadii) {
  const Footprint a = discFootprint({0.05, 0.05}, 0.045);
  const Footprint b = discFootprint({0.05, 0.05}, 0.085);
  EXPECT_NEAR(gap(a, b), -0.13, kFootprintEps);
  EXPECT_TRUE(overlaps(a, b));
}

TEST(Gap, UtensilToDisc) {
  const Footprint fork = itemFootprint(makeUtensil("f", 0.0, 0.0, 0.0), dims());
  // Beside the long side, beyond the short end, and off a corner.
  EXPECT_NEAR(gap(fork, discFootprint({0.0, 0.1}, 0.045)), 0.1 - 0.009 - 0.045, kFootprintEps);
  EXPECT_NEAR(gap(discFootprint({0.2, 0.0}, 0.045), fork), 0.2 - 0.085 - 0.045, kFootprintEps);
  EXPECT_NEAR(gap(fork, discFootprint({0.085 + 0.03, 0.009 + 0.04}, 0.045)), 0.05 - 0.045,
              kFootprintEps);
  // Rotated a quarter turn: the long side now faces x.
  const Footprint turned = itemFootprint(makeUtensil("t", 0.0, 0.0, kPi / 2), dims());
  EXPECT_NEAR(gap(turned, discFootprint({0.1, 0.0}, 0.045)), 0.1 - 0.009 - 0.045, 1e-9);
  EXPECT_NEAR(gap(turned, discFootprint({0.0, -0.2}, 0.085)), 0.2 - 0.085 - 0.085, 1e-9);
  // A cup resting across the fork overlaps it.
  EXPECT_TRUE(overlaps(fork, discFootprint({0.05, 0.03}, 0.045)));
  EXPECT_LT(gap(fork, discFootprint({0.05, 0.03}, 0.045)), 0.0);
}

TEST(Gap, UtensilToUtensil) {
  const Footprint a = itemFootprint(makeUtensil("a", 0.0, 0.0, 0.0), dims());
  // Parallel, side by side.
  const Footprint apart = itemFootprint(makeUtensil("b", 0.0, 0.03, 0.0), dims());
  EXPECT_NEAR(gap(a, apart), 0.03 - 0.018, kFootprintEps);
  EXPECT_FALSE(overlaps(a, apart));
  // Parallel, touching along the long side.
  const Footprint touching = itemFootprint(makeUtensil("c", 0.05, 0.018, 0.0), dims());
  EXPECT_NEAR(gap(a, touching), 0.0, kFootprintEps);
  EXPECT_FALSE(overlaps(a, touching));
  // End to end along the axis.
  const Footprint in_line = itemFootprint(makeUtensil("d", 0.2, 0.0, 0.0), dims());
  EXPECT_NEAR(gap(a, in_line), 0.2 - 0.17, kFootprintEps);
  // Crossing at right angles: must overlap.
  const Footprint crossing = itemFootprint(makeUtensil("e", 0.0, 0.0, kPi / 2), dims());
  EXPECT_LT(gap(a, crossing), 0.0);
  EXPECT_TRUE(overlaps(a, crossing));
  EXPECT_TRUE(overlaps(crossing, a));
  // Crossing at an angle, off centre.
  const Footprint slanted = itemFootprint(makeUtensil("g", 0.04, 0.01, 0.7), dims());
  EXPECT_LT(gap(a, slanted), 0.0);
  EXPECT_TRUE(overlaps(slanted, a));
}

TEST(Gap, PartialOverlapOfParallelUtensilsIsThePenetrationDepth) {
  const Footprint a = itemFootprint(makeUtensil("a", 0.0, 0.0, 0.0), dims());
  const Footprint b = itemFootprint(makeUtensil("b", 0.1, 0.005, 0.0), dims());
  // Separating along y needs 0.018 - 0.005; along x 0.17 - 0.1.
  EXPECT_NEAR(gap(a, b), -0.013, kFootprintEps);
}

// gap() is documented as "minus the penetration depth along the best separating axis". When
// one hull's projection lies inside the other's on every axis, the depth is the distance the
// hull must move to clear the other, not the length of the projections' overlap.
TEST(Gap, ContainedProjectionsGiveTheFullPenetrationDepth) {
  const Footprint along_x = itemFootprint(makeUtensil("a", 0.0, 0.0, 0.0), dims());
  const Footprint along_y = itemFootprint(makeUtensil("b", 0.0, 0.0, kPi / 2), dims());
  // Either utensil must move 0.085 + 0.009 along x or y to clear the other.
  EXPECT_NEAR(gap(along_x, along_y), -0.094, 1e-9);
  // A cup centred on a fork must move 0.009 + 0.045 sideways to clear it.
  EXPECT_NEAR(gap(along_x, discFootprint({0.0, 0.0}, 0.045)), -0.054, 1e-9);
  // A point at the fork's centre lies 0.009 inside it, so it overlaps.
  EXPECT_NEAR(gap(along_x, discFootprint({0.0, 0.0}, 0.0)), -0.009, 1e-9);
  EXPECT_TRUE(overlaps(along_x, discFootprint({0.0, 0.0}, 0.0)));
}

TEST(Sweep, OfADiscIsACapsule) {
  const Footprint cup = discFootprint({0.0, 0.0}, 0.045);
  const Footprint path = sweep(cup, {0.2, 0.0});
  ASSERT_EQ(path.hull.size(), 2u);
  EXPECT_DOUBLE_EQ(path.radius, 0.045);
  // Beside the path: gap d - r for a point at distance d.
  for (const double d : {0.02, 0.06, 0.1}) {
    EXPECT_NEAR(gap(path, discFootprint({0.1, d}, 0.0)), d - 0.045, kFootprintEps) << "d = " << d;
    EXPECT_NEAR(gap(discFootprint({0.07, -d}, 0.0), path), d - 0.045, kFootprintEps) << "d = " << d;
  }
  // Past either end the capsule is round.
  EXPECT_NEAR(gap(path, discFootprint({0.3, 0.0}, 0.0)), 0.1 - 0.045, kFootprintEps);
  EXPECT_NEAR(gap(path, discFootprint({0.23, 0.04}, 0.0)), 0.05 - 0.045, kFootprintEps);
  EXPECT_NEAR(gap(path, discFootprint({-0.06, 0.0}, 0.0)), 0.06 - 0.045, kFootprintEps);
  // On the path.
  EXPECT_NEAR(gap(path, discFootprint({0.15, 0.0}, 0.0)), -0.045, kFootprintEps);
  EXPECT_TRUE(overlaps(path, discFootprint({0.15, 0.0}, 0.01)));
  // A bowl next to the path, just clear of it.
  EXPECT_FALSE(overlaps(path, discFootprint({0.1, 0.131}, 0.085)));
}

TEST(Sweep, OfARectangleCoversStartEndAndBetween) {
  const Footprint fork = itemFootprint(makeUtensil("f", 0.0, 0.0, 0.0), dims());
  const Footprint path = sweep(fork, {0.0, 0.1});
  EXPECT_EQ(path.radius, 0.0);
  ASSERT_EQ(path.hull.size(), 4u);
  EXPECT_NEAR(signedArea(path.hull), 0.17 * (0.018 + 0.1), kFootprintEps);
  EXPECT_LT(gap(path, discFootprint({0.0, 0.05}, 0.01)), 0.0);
  EXPECT_TRUE(overlaps(path, discFootprint({0.0, 0.05}, 0.01)));
  EXPECT_NEAR(gap(path, discFootprint({0.0, 0.109 + 0.02}, 0.0)), 0.02, kFootprintEps);
  const Footprint still = sweep(fork, {0.0, 0.0});
  EXPECT_NEAR(signedArea(still.hull), signedArea(fork.hull), kFootprintEps);
  EXPECT_EQ(still.hull.size(), 4u);
}

TEST(TableMargin, DiscsAtTheEdges) {
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c"), dims()), kTable), 0.305 - 0.045,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c", 0.345, 0.0), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c", -0.345, 0.0), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c", 0.0, 0.26), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c", 0.0, -0.26), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeCup("c", 0.36, 0.0), dims()), kTable), -0.015,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeBowl("b", 0.305, 0.22), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeBowl("b", -0.305, -0.25), dims()), kTable), -0.03,
              kFootprintEps);
  EXPECT_LT(tableMargin(itemFootprint(makeBowl("b", 0.5, 0.0), dims()), kTable), 0.0);
}

TEST(TableMargin, UtensilsAtTheEdges) {
  EXPECT_NEAR(tableMargin(itemFootprint(makeUtensil("u", 0.305, 0.0, 0.0), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeUtensil("u", 0.0, 0.296, 0.0), dims()), kTable), 0.0,
              kFootprintEps);
  EXPECT_NEAR(tableMargin(itemFootprint(makeUtensil("u", 0.0, -0.22, kPi / 2), dims()), kTable),
              0.0, 1e-9);
  EXPECT_NEAR(tableMargin(itemFootprint(makeUtensil("u", 0.381, 0.0, kPi / 2), dims()), kTable),
              0.0, 1e-9);
  // Along x, a fork 0.31 from the centre sticks 0.005 over the edge.
  EXPECT_NEAR(tableMargin(itemFootprint(makeUtensil("u", 0.31, 0.0, 0.0), dims()), kTable), -0.005,
              kFootprintEps);
  // Diagonal: the reach along x is (0.085 + 0.009) / sqrt(2).
  const double reach = (0.085 + 0.009) / std::numbers::sqrt2;
  EXPECT_NEAR(
      tableMargin(itemFootprint(makeUtensil("u", 0.39 - reach, 0.0, kPi / 4), dims()), kTable), 0.0,
      1e-9);
  // On a larger table the same fork fits.
  EXPECT_GT(
      tableMargin(itemFootprint(makeUtensil("u", 0.31, 0.0, 0.0), dims()), TableSize{1.0, 1.0}),
      0.0);
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const std::vector<Vec2> hull = convexHull({{0.5, 0.5},
                                             {1.0, 1.0},
                                             {0.0, 0.0},
                                             {0.5, 0.0},
                                             {1.0, 0.0},
                                             {1.0, 0.5},
                                             {0.0, 1.0},
                                             {0.2, 0.7},
                                             {0.0, 0.5},
                                             {0.5, 1.0},
                                             {1.0, 1.0}});
  const std::vector<Vec2> expected{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  EXPECT_EQ(hull, expected);
  EXPECT_GT(signedArea(hull), 0.0);
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(convexHull({}).empty());
  EXPECT_EQ(convexHull({{0.3, 0.1}}), (std::vector<Vec2>{{0.3, 0.1}}));
  EXPECT_EQ(convexHull({{0.3, 0.1}, {0.3, 0.1}}), (std::vector<Vec2>{{0.3, 0.1}}));
  EXPECT_EQ(convexHull({{2.0, 2.0}, {0.0, 0.0}, {1.0, 1.0}, {3.0, 3.0}}),
            (std::vector<Vec2>{{0.0, 0.0}, {3.0, 3.0}}));
  const std::vector<Vec2> triangle = convexHull({{0.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}});
  ASSERT_EQ(triangle.size(), 3u);
  EXPECT_GT(signedArea(triangle), 0.0);
}

TEST(Angles, WrapAngleAndAxisAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, kFootprintEps);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, kFootprintEps);
  EXPECT_NEAR(wrapAngle(kPi), kPi, kFootprintEps);
  EXPECT_NEAR(wrapAngle(0.3 + 4 * kPi), 0.3, 1e-9);
  EXPECT_NEAR(wrapAxisAngle(-0.5), kPi - 0.5, kFootprintEps);
  EXPECT_NEAR(wrapAxisAngle(kPi + 0.25), 0.25, kFootprintEps);
  EXPECT_EQ(wrapAxisAngle(kPi), 0.0);
  EXPECT_EQ(wrapAxisAngle(0.4), 0.4);
  for (double t = -10.0; t < 10.0; t += 0.37) {
    const double a = wrapAxisAngle(t);
    EXPECT_GE(a, 0.0);
    EXPECT_LT(a, kPi);
    const double w = wrapAngle(t);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
  }
}

}  // namespace
}  // namespace busboy
