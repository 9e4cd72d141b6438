// The single-item detector on rendered frames: kinds, table-frame centres, utensil axes.
#include "perception/item_detector.h"

#include <numbers>

#include "twin_test_support.h"

namespace busboy {
namespace {

using test::TwinTest;

class ItemDetectorTest : public TwinTest {};

const DetectedItem* nearestOfKind(const Detection& d, Kind kind, double x, double y) {
  const DetectedItem* best = nullptr;
  for (const DetectedItem& it : d.items) {
    if (it.item.kind != kind) continue;
    if (!best || distance(it.item.centre(), Vec2{x, y}) < distance(best->item.centre(), Vec2{x, y})) best = &it;
  }
  return best;
}

double axisError(double a, double b) {
  const double d = std::abs(wrapAxisAngle(a) - wrapAxisAngle(b));
  return std::min(d, std::numbers::pi - d);
}

TEST_F(ItemDetectorTest, FindsEveryKindWhereItIsEvenAtTheCorners) {
  const std::vector<Item> truth{test::cup("cup-1", 0.33, 0.25),    test::cup("cup-2", -0.33, -0.25),
                                test::bowl("bowl-1", 0.0, 0.0),    test::bowl("bowl-2", -0.29, 0.2),
                                test::fork("fork-1", 0.2, -0.2, 0.4), test::spoon("spoon-1", -0.05, 0.2, 2.2)};
  std::vector<std::vector<Item>> stacks;
  for (const Item& it : truth) stacks.push_back({it});
  const RgbdFrame frame = shoot(test::tableWith(stacks), 3);
  const Detection d = detectItems(frame);
  EXPECT_EQ(d.items.size(), truth.size());
  EXPECT_TRUE(d.unexplained.empty()) << d.unexplained.front();
  for (const Item& t : truth) {
    const DetectedItem* found = nearestOfKind(d, t.kind, t.x, t.y);
    ASSERT_NE(found, nullptr) << t.id;
    EXPECT_LT(distance(found->item.centre(), t.centre()), 0.003) << t.id;
    EXPECT_GT(found->confidence, 0.5) << t.id;
    if (t.kind == Kind::Utensil) {
      EXPECT_LT(axisError(found->item.theta, t.theta), 3.0 * std::numbers::pi / 180.0) << t.id;
    }
  }
}

TEST_F(ItemDetectorTest, ReportsWhatItCannotExplain) {
  // Two forks crossing: neither long and narrow nor a ring.
  const RgbdFrame frame = shoot(test::tableWith({{test::fork("fork-1", 0.0, 0.0, 0.0)},
                                                 {test::fork("fork-2", 0.0, 0.0, 1.571)}}));
  const Detection d = detectItems(frame);
  EXPECT_TRUE(d.items.empty());
  ASSERT_EQ(d.unexplained.size(), 1u);
  EXPECT_NE(d.unexplained[0].find("no known kind"), std::string::npos);
}

TEST_F(ItemDetectorTest, AnEmptyTableHasNothing) {
  const Detection d = detectItems(shoot(test::tableWith({})));
  EXPECT_TRUE(d.items.empty());
  EXPECT_TRUE(d.unexplained.empty());
  EXPECT_TRUE(d.state.empty());
}

}  // namespace
}  // namespace busboy
