// Depth back-projected into the table frame: heights and positions from rendered frames.
#include "perception/height_map.h"

#include "twin_test_support.h"

namespace busboy {
namespace {

using test::TwinTest;

class HeightMapTest : public TwinTest {};

TEST_F(HeightMapTest, TheBareTableIsAtHeightZeroEverywhere) {
  const RgbdFrame frame = shoot(test::tableWith({}));
  const HeightMap map(frame, defaultCell().table);
  EXPECT_GT(map.coverage(), 0.99);
  double worst = 0.0;
  for (int r = 0; r < map.rows(); r += 7) {
    for (int c = 0; c < map.columns(); c += 7) {
      if (const auto h = map.at(c, r)) worst = std::max(worst, std::abs(*h));
    }
  }
  EXPECT_LT(worst, 0.002);  // depth is quantised to 1 mm
}

TEST_F(HeightMapTest, RimsStandWhereTheItemsAreEvenAtTheTableEdges) {
  // A cup near a corner: seen from the side, its rim projects centimetres outward in the image,
  // but back-projected depth puts it where it is.
  const double x = 0.33;
  const double y = -0.25;
  const RgbdFrame frame = shoot(test::tableWith({{test::cup("cup-1", x, y)}}));
  const HeightMap map(frame, defaultCell().table, 0.001);
  // The highest cells form the rim ring: their mean is the cup's centre, their height the cup's.
  double sx = 0.0, sy = 0.0, top = 0.0;
  int n = 0;
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.columns(); ++c) {
      const auto h = map.at(c, r);
      if (!h || *h < 0.0885) continue;  // the lip itself: the walls below it are seen from one side
      const Eigen::Vector2d p = map.cellCentre(c, r);
      sx += p.x();
      sy += p.y();
      top = std::max(top, *h);
      ++n;
    }
  }
  ASSERT_GT(n, 50);
  EXPECT_NEAR(top, 0.090, 0.002);
  EXPECT_NEAR(sx / n, x, 0.002);
  EXPECT_NEAR(sy / n, y, 0.002);
  // The cup's floor is 5 mm up; the table beside it at 0.
  EXPECT_NEAR(*map.heightAt(x, y), 0.005, 0.002);
  EXPECT_NEAR(*map.heightAt(x - 0.06, y), 0.0, 0.002);
  EXPECT_FALSE(map.heightAt(1.0, 0.0).has_value());
}

TEST_F(HeightMapTest, RejectsAFrameWhoseDepthDoesNotMatch) {
  RgbdFrame frame = shoot(test::tableWith({}));
  frame.depth_mm.resize(10);
  EXPECT_THROW(HeightMap(frame, defaultCell().table), FrameError);
}

}  // namespace
}  // namespace busboy
