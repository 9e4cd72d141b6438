// Grasp candidates (Section II-C): rim points for dishes, the middle of the axis for utensils,
// and the centred pose of a multi-object grasp.
#include "planning/grasp_candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planning/rules.h"
#include "scene_builders.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::loose;
using test::model;

constexpr double kPi = std::numbers::pi;

// |sin| of the angle between an undirected axis and a vector: 0 when parallel.
double misalignment(double axis, Vec2 v) {
  return std::abs(cross(direction(axis), (1.0 / norm(v)) * v));
}

TEST(GraspCandidates, SingleCupGraspLiesOnTheRimClosingAlongTheRadius) {
  const TableState s = loose({cup("cup-1", 0.1, -0.05)});
  for (const double angle : {0.0, 0.7, 2.5, 4.0, -1.0}) {
    const GraspPose g = singleGraspPose(s, {0, 0}, angle, model());
    const Vec2 radial = planar(g.point) - Vec2{0.1, -0.05};
    EXPECT_NEAR(norm(radial), 0.045, 1e-12) << angle;
    EXPECT_NEAR(misalignment(g.theta, radial), 0.0, 1e-12) << angle;
    EXPECT_GE(g.theta, 0.0);
    EXPECT_LT(g.theta, kPi);
    EXPECT_NEAR(g.point.z, 0.09 - 0.015, 1e-12);  // top lip less rim_grasp_depth
  }
  const GraspPose g = singleGraspPose(s, {0, 0}, 0.7, model());
  EXPECT_NEAR(g.theta, 0.7, 1e-12);
  EXPECT_NEAR(g.point.x, 0.1 + 0.045 * std::cos(0.7), 1e-12);
  EXPECT_NEAR(g.point.y, -0.05 + 0.045 * std::sin(0.7), 1e-12);
}

TEST(GraspCandidates, SingleBowlGraspUsesTheBowlRim) {
  const TableState s = loose({bowl("bowl-1", -0.2, 0.1)});
  const GraspPose g = singleGraspPose(s, {0, 0}, 1.9, model());
  EXPECT_NEAR(distance(planar(g.point), Vec2{-0.2, 0.1}), 0.085, 1e-12);
  EXPECT_NEAR(g.theta, 1.9, 1e-12);
  EXPECT_NEAR(g.point.z, 0.045, 1e-12);
  EXPECT_NEAR(unitGraspRadius(s, {0, 0}, model()), 0.085, 1e-12);
}

TEST(GraspCandidates, StackGraspIsOnTheBottomRimAtTheHighestLip) {
  // A cup in a bowl: the cup's lip (0.005 + 0.09) is the highest.
  const TableState s = test::stacks({{bowl("bowl-1", 0.0, 0.0), cup("cup-1", 0.0, 0.0)}});
  const GraspPose whole = singleGraspPose(s, {0, 0}, 0.0, model());
  EXPECT_NEAR(whole.point.x, 0.085, 1e-12);
  EXPECT_NEAR(whole.point.z, 0.095 - 0.015, 1e-12);
  const GraspPose top = singleGraspPose(s, {0, 1}, 0.0, model());
  EXPECT_NEAR(top.point.x, 0.045, 1e-12);
  EXPECT_NEAR(top.point.z, 0.08, 1e-12);
}

TEST(GraspCandidates, UtensilGraspIsAtItsCentreAcrossTheAxis) {
  const TableState s = loose({fork("fork-1", 0.1, -0.05, 0.3)});
  const GraspPose g = singleGraspPose(s, {0, 0}, 2.0, model());  // the rim angle is ignored
  EXPECT_NEAR(g.point.x, 0.1, 1e-12);
  EXPECT_NEAR(g.point.y, -0.05, 1e-12);
  EXPECT_NEAR(g.point.z, 0.015, 1e-12);
  EXPECT_NEAR(g.theta, 0.3 + 0.5 * kPi, 1e-12);
  EXPECT_NEAR(dot(direction(g.theta), direction(0.3)), 0.0, 1e-12);
  EXPECT_NEAR(unitGraspRadius(s, {0, 0}, model()), 0.0, 1e-15);
  // An axis past pi/2 wraps into [0, pi).
  const TableState t = loose({fork("fork-2", 0.0, 0.0, 2.0)});
  const GraspPose h = singleGraspPose(t, {0, 0}, 0.0, model());
  EXPECT_NEAR(h.theta, 2.0 + 0.5 * kPi - kPi, 1e-12);
}

TEST(GraspCandidates, MultiGraspPoseIsCentredBetweenTheFacingRimPoints) {
  const Vec2 ca{-0.1, 0.0};
  const Vec2 cb{0.0, 0.06};
  const TableState s = loose({cup("cup-a", ca.x, ca.y), cup("cup-b", cb.x, cb.y)});
  const double d = distance(ca, cb);
  const Vec2 u = (1.0 / d) * (cb - ca);
  const MultiGraspGeometry geo = multiGraspGeometry(s, {0, 0}, {1, 0}, model());
  EXPECT_NEAR(distance(geo.point_a, ca + 0.045 * u), 0.0, 1e-12);
  EXPECT_NEAR(distance(geo.point_b, cb - 0.045 * u), 0.0, 1e-12);
  EXPECT_NEAR(geo.lateral_distance, d - 0.09, 1e-12);

  const GraspPose g = multiGraspPose(s, {0, 0}, {1, 0}, model());
  const Vec2 mid = 0.5 * (ca + cb);  // equal radii: the midpoint of the centres too
  EXPECT_NEAR(g.point.x, mid.x, 1e-12);
  EXPECT_NEAR(g.point.y, mid.y, 1e-12);
  EXPECT_NEAR(g.point.z, 0.075, 1e-12);
  EXPECT_NEAR(misalignment(g.theta, cb - ca), 0.0, 1e-12);

  const Grasp grasp = makeMultiGrasp(s, {0, 0}, {1, 0}, model());
  EXPECT_EQ(grasp.targets, (std::vector<std::string>{"cup-a", "cup-b"}));
  EXPECT_EQ(grasp.pose, g);
  EXPECT_TRUE(isAllowed(Action{grasp}, s, model()));
}

TEST(GraspCandidates, MultiGraspOfUnequalDishesCentresBetweenTheRimsNotTheCentres) {
  // A bowl in a bowl (grasp height 0.065) beside a cup (0.075): within the height threshold.
  const TableState s =
      test::stacks({{bowl("b1", 0.0, 0.0), bowl("b2", 0.0, 0.0)}, {cup("c1", 0.16, 0.0)}});
  const MultiGraspGeometry geo = multiGraspGeometry(s, {0, 0}, {1, 0}, model());
  EXPECT_NEAR(geo.point_a.x, 0.085, 1e-12);
  EXPECT_NEAR(geo.point_b.x, 0.115, 1e-12);
  EXPECT_NEAR(geo.lateral_distance, 0.03, 1e-12);
  const GraspPose g = multiGraspPose(s, {0, 0}, {1, 0}, model());
  EXPECT_NEAR(g.point.x, 0.1, 1e-12);
  EXPECT_NEAR(g.point.y, 0.0, 1e-12);
  EXPECT_NEAR(g.point.z, 0.065, 1e-12);  // the lower of the two grasp heights
  EXPECT_NEAR(misalignment(g.theta, Vec2{1.0, 0.0}), 0.0, 1e-12);
  EXPECT_TRUE(checkMultiGrasp(s, {0, 0}, {1, 0}, model()));
}

TEST(GraspCandidates, MakeSingleGraspNamesTheUnitsLowestItem) {
  const TableState s = test::stacks({{bowl("b1", 0.0, 0.0), cup("c1", 0.0, 0.0)}});
  EXPECT_EQ(makeSingleGrasp(s, {0, 0}, 0.0, model()).targets, std::vector<std::string>{"b1"});
  EXPECT_EQ(makeSingleGrasp(s, {0, 1}, 0.0, model()).targets, std::vector<std::string>{"c1"});
}

}  // namespace
}  // namespace busboy
