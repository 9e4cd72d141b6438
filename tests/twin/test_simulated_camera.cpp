// The simulated D455's geometry, noise off: every item shows where the intrinsics put it, at the
// depths its dimensions and its stack imply, dark on the white table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "twin_test_support.h"

namespace busboy {
namespace {

using test::depthAt;
using test::depthStats;
using test::inside;
using test::kCameraHeightMm;
using test::nearest;
using test::predictedPixel;
using test::rayRadius;
using test::RimCentre;
using test::rimCentre;

// A utensil's surface stands at least 3 mm above the table, the table reads 830 mm.
constexpr double kAboveTableMm = kCameraHeightMm - 2.0;

class CameraGeometry : public test::TwinTest {};

struct Dish {
  Item item;
  double rim_z;  // m
};

TEST_F(CameraGeometry, DishRimsAreCentredWhereTheIntrinsicsProjectThemEvenAtTheCorners) {
  const CellParameters& cell = defaultCell();
  const Dish dishes[] = {
      {test::cup("cup-centre", 0.05, 0.03), cell.tableware.cups[0].height},
      {test::cup("cup-ne", 0.31, 0.22), cell.tableware.cups[0].height},
      {test::cup("cup-nw", -0.31, 0.22), cell.tableware.cups[0].height},
      {test::cup("cup-sw", -0.31, -0.22), cell.tableware.cups[0].height},
      {test::cup("cup-se", 0.31, -0.22), cell.tableware.cups[0].height},
      {test::bowl("bowl-w", -0.12, 0.0), cell.tableware.bowls[0].height},
  };
  std::vector<std::vector<Item>> stacks;
  for (const Dish& d : dishes) stacks.push_back({d.item});
  const RgbdFrame f = shoot(test::tableWith(stacks));
  for (const Dish& d : dishes) {
    SCOPED_TRACE(d.item.id);
    const Eigen::Vector2d expected = predictedPixel(f, {d.item.x, d.item.y, d.rim_z});
    const RimCentre rim = rimCentre(f, expected, 80, kCameraHeightMm - 1000.0 * d.rim_z);
    ASSERT_GT(rim.chords, 50);
    // Well within a pixel (measured: under 0.1 px), so that a half-pixel slip in the principal
    // point's convention would fail too.
    EXPECT_NEAR(rim.at.x(), expected.x(), 0.25);
    EXPECT_NEAR(rim.at.y(), expected.y(), 0.25);
    // Through the centre of the floor, 5 mm above the base, the camera sees the floor.
    const Eigen::Vector2d floor = predictedPixel(f, {d.item.x, d.item.y, 0.005});
    EXPECT_NEAR(depthAt(f, nearest(floor.x()), nearest(floor.y())), kCameraHeightMm - 5.0, 2.0);
  }
}

// Another camera: other intrinsics (principal point off the image centre), turned about its
// optical axis and shifted. Rims still centre on their projections.
TEST_F(CameraGeometry, AnotherCameraPoseAndIntrinsicsProjectAlike) {
  Eigen::Isometry3d pose = overheadCameraPose(defaultCell());
  pose.linear() =
      pose.linear() * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() += Eigen::Vector3d(0.03, -0.02, 0.05);
  SimulatedCamera other(CameraIntrinsics{320, 240, 400.0, 380.0, 150.3, 110.7}, pose,
                        CameraNoise{false});
  const Item cup = test::cup("cup-1", 0.12, 0.05), bowl = test::bowl("bowl-1", -0.1, -0.06);
  scene().setTable(test::tableWith({{cup}, {bowl}}));
  Rng rng(1);
  const RgbdFrame f = other.capture(scene(), rng);
  const double camera_mm = 1000.0 * pose.translation().z();
  for (const auto& [item, rim_z] : {std::pair{cup, 0.09}, std::pair{bowl, 0.06}}) {
    SCOPED_TRACE(item.id);
    const Eigen::Vector2d expected = predictedPixel(f, {item.x, item.y, rim_z});
    const RimCentre rim = rimCentre(f, expected, 60, camera_mm - 1000.0 * rim_z);
    ASSERT_GT(rim.chords, 20);
    EXPECT_NEAR(rim.at.x(), expected.x(), 0.5);
    EXPECT_NEAR(rim.at.y(), expected.y(), 0.5);
    const Eigen::Vector2d floor = predictedPixel(f, {item.x, item.y, 0.005});
    EXPECT_NEAR(depthAt(f, nearest(floor.x()), nearest(floor.y())), camera_mm - 5.0, 2.0);
  }
}

// Extent of the pixels above the table along row v (or column u), within [from, to].
std::pair<int, int> darkSpan(const RgbdFrame& f, int fixed, int from, int to, bool along_row) {
  int lo = to + 1;
  int hi = from - 1;
  for (int t = from; t <= to; ++t) {
    const int u = along_row ? t : fixed;
    const int v = along_row ? fixed : t;
    if (inside(f, u, v) && depthAt(f, u, v) <= kAboveTableMm) {
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
  }
  return {lo, hi};
}

// A utensil along x: the midpoint of its ends' silhouette and the middle of its width at its
// centre match the projection; its highest point, 15 mm up at the middle, reads 815 mm.
TEST_F(CameraGeometry, UtensilsAreCentredWhereTheIntrinsicsProjectThem) {
  const UtensilDimensions& dims = defaultCell().tableware.utensil;
  const Item utensils[] = {test::fork("fork-ne", 0.22, 0.22, 0.0),
                           test::spoon("spoon-sw", -0.2, -0.17, 0.0),
                           test::fork("fork-centre", 0.0, 0.0, 0.0)};
  std::vector<std::vector<Item>> stacks;
  for (const Item& u : utensils) stacks.push_back({u});
  const RgbdFrame f = shoot(test::tableWith(stacks));
  for (const Item& item : utensils) {
    SCOPED_TRACE(item.id);
    const Eigen::Vector2d top = predictedPixel(f, {item.x, item.y, dims.highest_point});
    // Ends: vertical faces 3 mm tall at x +- length / 2, resting on the table.
    double left = 1e9;
    double right = -1e9;
    for (const double z : {0.0, 0.003}) {
      left = std::min(left, predictedPixel(f, {item.x - dims.length / 2, item.y, z}).x());
      right = std::max(right, predictedPixel(f, {item.x + dims.length / 2, item.y, z}).x());
    }
    int lo = 100000;
    int hi = -1;
    for (int v = nearest(top.y()) - 12; v <= nearest(top.y()) + 12; ++v) {
      const auto [a, b] = darkSpan(f, v, nearest(left) - 20, nearest(right) + 20, true);
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
    EXPECT_NEAR(0.5 * (lo + hi), 0.5 * (left + right), 1.0)
        << "ends at pixels " << lo << " and " << hi;
    const auto [vlo, vhi] =
        darkSpan(f, nearest(top.x()), nearest(top.y()) - 20, nearest(top.y()) + 20, false);
    ASSERT_LE(vlo, vhi);
    EXPECT_NEAR(0.5 * (vlo + vhi), top.y(), 1.0);
    EXPECT_NEAR(depthAt(f, nearest(top.x()), nearest(top.y())),
                kCameraHeightMm - 1000.0 * dims.highest_point, 2.0);
  }
}

// theta turns a utensil counter-clockwise seen from above; the image's v runs along -y, so its
// axis shows at -theta. The spoon's bowl (wide) is at +x of its own frame.
TEST_F(CameraGeometry, UtensilsLieAlongTheirAngleWithTheSpoonBowlForward) {
  const double theta = 0.6;
  const Item spoon = test::spoon("spoon-1", -0.1, 0.1, theta);
  const RgbdFrame f = shoot(test::tableWith({{spoon}}));
  const Eigen::Vector2d c = predictedPixel(f, {spoon.x, spoon.y, 0.0});
  double su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  int n = 0;
  for (int v = nearest(c.y()) - 90; v <= nearest(c.y()) + 90; ++v) {
    for (int u = nearest(c.x()) - 90; u <= nearest(c.x()) + 90; ++u) {
      if (!inside(f, u, v) || depthAt(f, u, v) > kAboveTableMm) continue;
      su += u, sv += v, suu += double(u) * u, svv += double(v) * v, suv += double(u) * v;
      ++n;
    }
  }
  ASSERT_GT(n, 300);
  const double mu = su / n, mv = sv / n;
  const double cuu = suu / n - mu * mu, cvv = svv / n - mv * mv, cuv = suv / n - mu * mv;
  EXPECT_NEAR(0.5 * std::atan2(2.0 * cuv, cuu - cvv), -theta, 0.02);
  // Dark pixels across the utensil 0.06 m ahead of and behind its centre: the bowl is wider.
  const auto across = [&](double s) {
    const Eigen::Vector3d p(spoon.x + s * std::cos(theta), spoon.y + s * std::sin(theta), 0.003);
    const Eigen::Vector3d side(-std::sin(theta), std::cos(theta), 0.0);
    int dark = 0;
    for (int k = -40; k <= 40; ++k) {
      const Eigen::Vector2d px = predictedPixel(f, p + side * (0.0005 * k));
      dark += depthAt(f, nearest(px.x()), nearest(px.y())) <= kAboveTableMm ? 1 : 0;
    }
    return dark * 0.5;  // mm of width
  };
  EXPECT_NEAR(across(0.06), 18.0, 2.5);
  EXPECT_NEAR(across(-0.06), 9.0, 2.5);
}

TEST_F(CameraGeometry, TablewareIsDarkOnTheWhiteTable) {
  const Item items[] = {test::cup("cup-1", 0.2, 0.12), test::bowl("bowl-1", -0.18, 0.1),
                        test::fork("fork-1", 0.1, -0.15, 0.3),
                        test::spoon("spoon-1", -0.2, -0.12, -0.4)};
  std::vector<std::vector<Item>> stacks;
  for (const Item& i : items) stacks.push_back({i});
  const RgbdFrame f = shoot(test::tableWith(stacks));
  const TablewareDimensions& dims = defaultCell().tableware;
  for (const Item& item : items) {
    SCOPED_TRACE(item.id);
    const double rim = item.kind == Kind::Utensil ? dims.utensil.length / 2
                                                  : dishDimensions(item, dims).rim_radius;
    const Eigen::Vector2d c = predictedPixel(f, {item.x, item.y, 0.0});
    const int half = nearest(1.8 * rim * 800.0);
    double item_sum = 0.0, table_sum = 0.0;
    int item_n = 0, table_n = 0;
    for (int v = nearest(c.y()) - half; v <= nearest(c.y()) + half; ++v) {
      for (int u = nearest(c.x()) - half; u <= nearest(c.x()) + half; ++u) {
        const double r = rayRadius(f, u, v, 0.0, item.x, item.y);
        const double d = depthAt(f, u, v);
        const bool on_item = item.kind == Kind::Utensil
                                 ? d <= kCameraHeightMm - 3.0 && r < rim
                                 : r < 0.8 * rim && d < kCameraHeightMm - 3.0;
        if (on_item) item_sum += test::lumaAt(f, u, v), ++item_n;
        if (r > 1.3 * rim && r < 1.6 * rim && std::abs(d - kCameraHeightMm) < 1.0) {
          table_sum += test::lumaAt(f, u, v), ++table_n;
        }
      }
    }
    ASSERT_GT(item_n, 50);
    ASSERT_GT(table_n, 200);
    EXPECT_LT(item_sum / item_n, 90.0);
    EXPECT_GT(table_sum / table_n, 150.0);
  }
}

// The rim ring (3 mm wide at the lip, 90 mm up) and the floor (5 mm up) at their depths, for a
// cup near the middle and one at a corner.
TEST_F(CameraGeometry, ACupsRimAndFloorShowAtTheDepthsItsHeightImplies) {
  const Item cups[] = {test::cup("cup-1", 0.05, 0.03), test::cup("cup-2", -0.31, 0.22)};
  const RgbdFrame f = shoot(test::tableWith({{cups[0]}, {cups[1]}}));
  for (const Item& cup : cups) {
    SCOPED_TRACE(cup.id);
    const Eigen::Vector2d c = predictedPixel(f, {cup.x, cup.y, 0.09});
    const auto rim = depthStats(f, nearest(c.x()), nearest(c.y()), 50, 740.0, [&](int u, int v) {
      const double r = rayRadius(f, u, v, 0.09, cup.x, cup.y);
      return r > 0.0428 && r < 0.0442;
    });
    ASSERT_GT(rim.count, 100);
    EXPECT_LE(rim.worst, 3.0) << "rim mean " << rim.mean;
    const auto floor = depthStats(f, nearest(c.x()), nearest(c.y()), 50, 825.0, [&](int u, int v) {
      // Rays reaching the floor within 2 cm of the axis that clear the lip's inner edge.
      return rayRadius(f, u, v, 0.005, cup.x, cup.y) < 0.02 &&
             rayRadius(f, u, v, 0.09, cup.x, cup.y) < 0.040;
    });
    ASSERT_GT(floor.count, 100);
    EXPECT_LE(floor.worst, 3.0) << "floor mean " << floor.mean;
  }
}

// Lip heights of stacks: a bowl in a bowl rises 20 mm (upper rim at 80 mm, the lower rim at
// 60 mm showing outside it on the side facing the camera); a cup in a bowl stands 5 mm up (its
// rim at 95 mm); a cup in a cup rises 20 mm (rim at 110 mm); a fork in a bowl lies on its floor.
TEST_F(CameraGeometry, StackLipHeightsShowInDepth) {
  const Item b1 = test::bowl("bowl-1", 0.25, 0.15), b2 = test::bowl("bowl-2", 0.25, 0.15);
  const Item b3 = test::bowl("bowl-3", -0.2, -0.1), c1 = test::cup("cup-1", -0.2, -0.1);
  const Item c2 = test::cup("cup-2", -0.25, 0.2), c3 = test::cup("cup-3", -0.25, 0.2);
  const Item b4 = test::bowl("bowl-4", 0.2, -0.15), f1 = test::fork("fork-1", 0.2, -0.15, 0.0);
  const RgbdFrame f = shoot(test::tableWith({{b1, b2}, {b3, c1}, {c2, c3}, {b4, f1}}));
  const auto ring = [&](const Item& at, double z, double r0, double r1, double min_upper_radius) {
    const Eigen::Vector2d c = predictedPixel(f, {at.x, at.y, z});
    return depthStats(f, nearest(c.x()), nearest(c.y()), 90, 830.0 - 1000.0 * z, [&](int u, int v) {
      const double r = rayRadius(f, u, v, z, at.x, at.y);
      return r > r0 && r < r1 && rayRadius(f, u, v, 0.08, at.x, at.y) > min_upper_radius;
    });
  };
  const auto upper_bowl = ring(b2, 0.08, 0.0828, 0.0842, 0.0);
  ASSERT_GT(upper_bowl.count, 200);
  EXPECT_LE(upper_bowl.worst, 3.0)
      << "upper bowl rim mean " << upper_bowl.mean << " mm, expected 750";
  const auto lower_bowl = ring(b1, 0.06, 0.0828, 0.0842, 0.0865);
  ASSERT_GT(lower_bowl.count, 20);
  EXPECT_LE(lower_bowl.worst, 3.0)
      << "lower bowl rim mean " << lower_bowl.mean << " mm, expected 770";
  const auto cup_in_bowl = ring(c1, 0.095, 0.0428, 0.0442, 0.0);
  ASSERT_GT(cup_in_bowl.count, 100);
  EXPECT_LE(cup_in_bowl.worst, 3.0) << "cup rim mean " << cup_in_bowl.mean << " mm, expected 735";
  const auto bowl_under_cup = ring(b3, 0.06, 0.0828, 0.0842, 0.0);
  ASSERT_GT(bowl_under_cup.count, 200);
  EXPECT_LE(bowl_under_cup.worst, 3.0)
      << "bowl rim mean " << bowl_under_cup.mean << " mm, expected 770";
  const auto cup_in_cup = ring(c3, 0.11, 0.0428, 0.0442, 0.0);
  ASSERT_GT(cup_in_cup.count, 100);
  EXPECT_LE(cup_in_cup.worst, 3.0)
      << "upper cup rim mean " << cup_in_cup.mean << " mm, expected 720";
  const Eigen::Vector2d floor = predictedPixel(f, {c1.x, c1.y, 0.010});
  EXPECT_NEAR(depthAt(f, nearest(floor.x()), nearest(floor.y())), 820.0, 2.0)
      << "floor of the cup in the bowl";
  const Eigen::Vector2d fork_top = predictedPixel(f, {f1.x, f1.y, 0.020});
  EXPECT_NEAR(depthAt(f, nearest(fork_top.x()), nearest(fork_top.y())), 810.0, 2.0)
      << "fork on the bowl's floor";
}

}  // namespace
}  // namespace busboy
