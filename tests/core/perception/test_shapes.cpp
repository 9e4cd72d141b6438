// The pieces of the detector that need no frame: circle fits, the fork and spoon shapes, stack
// compositions from rim heights, and the scoring of a detection.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "perception/circle_fit.h"
#include "perception/detection_score.h"
#include "perception/dish_finder.h"
#include "perception/utensil_shape.h"

namespace busboy {
namespace {

const TablewareDimensions& dims() { return defaultCell().tableware; }

TEST(CircleFit, FindsTheCircleThroughPointsFarFromTheOrigin) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 24;
    points.emplace_back(10.3 + 0.0435 * std::cos(a), -7.2 + 0.0435 * std::sin(a));
  }
  const std::optional<Circle> c = fitCircle(points);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre.x(), 10.3, 1e-9);
  EXPECT_NEAR(c->centre.y(), -7.2, 1e-9);
  EXPECT_NEAR(c->radius, 0.0435, 1e-9);
}

TEST(CircleFit, RefusesTooFewPointsAndALine) {
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 0}, {0, 1}}).has_value());
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k < 10; ++k) line.emplace_back(0.01 * k, 0.02 * k);
  EXPECT_FALSE(fitCircle(line).has_value());
}

WidthProfile profileOf(UtensilVariant v, bool head_positive, double widen) {
  WidthProfile p;
  for (int b = 0; b < WidthProfile::kBins; ++b) {
    const double s = WidthProfile::binCentre(b);
    const double w = utensilWidthAt(v, head_positive ? s : -s);
    if (w > 0.0) p.add(s, (w + widen) * WidthProfile::kBin);
    p.markBare(b);
  }
  return p;
}

TEST(UtensilShape, TellsForkFromSpoonEitherWayRoundAndWidened) {
  for (const UtensilVariant v : {UtensilVariant::Fork, UtensilVariant::Spoon}) {
    for (const bool head_positive : {true, false}) {
      const VariantFit fit = classifyVariant(profileOf(v, head_positive, 0.002));
      EXPECT_EQ(fit.variant, v) << toString(v) << " head " << head_positive;
      EXPECT_EQ(fit.head_positive, head_positive);
      EXPECT_GT(fit.confidence, 0.5);
    }
  }
}

TEST(UtensilShape, ASpoonHasAWaistWhereAForkIsFullWidth) {
  EXPECT_NEAR(utensilWidthAt(UtensilVariant::Fork, 0.038), 0.018, 1e-12);
  EXPECT_LT(utensilWidthAt(UtensilVariant::Spoon, 0.038), 0.01);
  EXPECT_EQ(utensilWidthAt(UtensilVariant::Fork, 0.09), 0.0);
  // The camera's pixels see the tines' material, the height map their outline.
  EXPECT_NEAR(utensilWidthAt(UtensilVariant::Fork, 0.065, WidthKind::Material), 0.011, 1e-12);
  EXPECT_NEAR(utensilWidthAt(UtensilVariant::Fork, 0.065, WidthKind::Outline), 0.0165, 1e-12);
  EXPECT_EQ(utensilWidthAt(UtensilVariant::Spoon, 0.06, WidthKind::Material),
            utensilWidthAt(UtensilVariant::Spoon, 0.06));
}

DishRing ring(Kind kind, double x, double lip) {
  DishRing r;
  r.dish = DishModel{kind, 0};
  r.centre = {x, 0.0};
  r.radius = dishDimensions(r.dish, dims()).rim_radius;
  r.lip_height = lip;
  r.coverage = 1.0;
  return r;
}

TEST(DishStacks, CompositionFollowsFromTheRimHeights) {
  // Three bowls (top lip 0.10), a bowl with a cup (0.06 and 0.095), two cups (0.11).
  const std::vector<DishStack> stacks =
      groupDishStacks({ring(Kind::Bowl, -0.2, 0.101), ring(Kind::Bowl, 0.0, 0.059),
                       ring(Kind::Cup, 0.002, 0.096), ring(Kind::Cup, 0.2, 0.111)},
                      dims());
  ASSERT_EQ(stacks.size(), 3u);
  const DishModel bowl{Kind::Bowl, 0};
  const DishModel cup{Kind::Cup, 0};
  EXPECT_EQ(stacks[0].dishes, (std::vector<DishModel>{bowl, bowl, bowl}));
  EXPECT_EQ(stacks[1].dishes, (std::vector<DishModel>{bowl, cup}));
  EXPECT_EQ(stacks[2].dishes, (std::vector<DishModel>{cup, cup}));
  EXPECT_NEAR(stacks[1].centre.x(), 0.002, 1e-12);  // the top ring's centre
  EXPECT_LT(stacks[0].height_error, 0.002);
  EXPECT_GT(stacks[0].confidence, 0.8);
}

TEST(DishStacks, TheSurfaceOfACupInABowl) {
  const std::vector<DishModel> stack{{Kind::Bowl, 0}, {Kind::Cup, 0}};
  EXPECT_NEAR(dishStackSurface(stack, 0.0, dims()), 0.01, 1e-12);  // the cup's floor, on the bowl's
  EXPECT_NEAR(dishStackSurface(stack, 0.044, dims()), 0.095, 1e-12);  // the cup's lip
  EXPECT_NEAR(dishStackSurface(stack, 0.084, dims()), 0.06, 1e-12);   // the bowl's lip
  EXPECT_EQ(dishStackSurface(stack, 0.09, dims()), 0.0);
}

Item at(const std::string& id, Kind kind, double x, double y, double theta = 0.0) {
  return Item{id, kind, kind == Kind::Utensil ? UtensilVariant::Fork : UtensilVariant::None,
              x,  y,    theta};
}

TEST(DetectionScore, CountsMissesPhantomsKindsAndStacks) {
  const TableState truth(
      defaultCell().table,
      {Stack{{at("bowl-1", Kind::Bowl, 0.0, 0.0), at("cup-1", Kind::Cup, 0.0, 0.0)}},
       Stack{{at("fork-1", Kind::Utensil, 0.2, 0.1, 0.5)}},
       Stack{{at("cup-2", Kind::Cup, -0.2, 0.1)}}});
  const TableState seen(
      defaultCell().table,
      {Stack{{at("a", Kind::Bowl, 0.001, 0.0), at("b", Kind::Bowl, 0.001, 0.0)}},
       Stack{{at("c", Kind::Utensil, 0.2, 0.103, 0.6)}}, Stack{{at("d", Kind::Cup, 0.1, -0.2)}}});
  const DetectionScore s = scoreDetection(truth, seen);
  EXPECT_EQ(s.true_items, 4);
  EXPECT_EQ(s.matched, 3);     // cup-2 missed, "d" a phantom
  EXPECT_EQ(s.kind_right, 2);  // cup-1 seen as a bowl
  EXPECT_EQ(s.true_stacks, 1);
  EXPECT_EQ(s.stacks_right, 0);
  EXPECT_NEAR(s.recall(), 0.75, 1e-12);
  EXPECT_NEAR(s.precision(), 0.75, 1e-12);
  ASSERT_EQ(s.angle_errors.size(), 1u);
  EXPECT_NEAR(s.angle_errors[0], 0.1, 1e-9);
  const auto has = [&](const std::string& m) {
    return std::find(s.mistakes.begin(), s.mistakes.end(), m) != s.mistakes.end();
  };
  EXPECT_TRUE(has("missed cup-2 at (-0.200, 0.100)"));
  EXPECT_TRUE(has("phantom cup at (0.100, -0.200)"));
  EXPECT_TRUE(has("cup-1 seen as a bowl"));
  EXPECT_TRUE(has("fork-1's axis seen 5.7 degrees off"));
  EXPECT_TRUE(has("stack bowl+cup at (0.000, 0.000) seen as bowl+bowl"));
}

}  // namespace
}  // namespace busboy
