// The detector on rendered frames of hand-placed scenes, with the camera's noise on: every kind,
// items at the table's corners, stacks, utensils in dishes and side by side, what it cannot
// explain, and tracking across a pull and a stack.
#include "perception/item_detector.h"

#include <numbers>

#include "model/scene_file.h"
#include "perception/detection_score.h"
#include "perception/tracker.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "twin_camera.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

using test::TwinTest;

class ItemDetectorTest : public TwinTest {
 protected:
  void SetUp() override {
    TwinTest::SetUp();
    camera().setNoise(CameraNoise{true});
  }
};

double axisError(double a, double b) {
  const double d = std::abs(wrapAxisAngle(a) - wrapAxisAngle(b));
  return std::min(d, std::numbers::pi - d);
}

std::string names(const Stack& s) {
  std::string out;
  for (const Item& it : s.items) {
    out += (out.empty() ? "" : "+") + std::string(typeName(it));
  }
  return out;
}

// The detected stack whose bottom is nearest (x, y), as "bowl+cup+fork".
std::string stackAt(const Detection& d, double x, double y) {
  const Stack* best = nullptr;
  for (const Stack& s : d.state.stacks()) {
    if (!best ||
        distance(s.bottom().centre(), Vec2{x, y}) < distance(best->bottom().centre(), Vec2{x, y}))
      best = &s;
  }
  return best && distance(best->bottom().centre(), Vec2{x, y}) < 0.01 ? names(*best) : "nothing";
}

// Every true item found where it is, of its kind, and nothing else.
void expectMatches(const TableState& truth, const Detection& d) {
  const DetectionScore s = scoreDetection(truth, d.state);
  for (const std::string& m : s.mistakes) ADD_FAILURE() << m;
  for (const double e : s.centre_errors) EXPECT_LT(e, 0.004);
  for (const double a : s.angle_errors) EXPECT_LT(a, 3.0 * std::numbers::pi / 180.0);
}

TEST_F(ItemDetectorTest, FindsEveryKindWhereItIsEvenAtTheCorners) {
  const TableState truth = test::tableWith({{test::cup("cup-1", 0.33, 0.25)},
                                            {test::cup("cup-2", -0.33, -0.25)},
                                            {test::bowl("bowl-1", 0.0, 0.0)},
                                            {test::bowl("bowl-2", -0.29, 0.2)},
                                            {test::fork("fork-1", 0.2, -0.2, 0.4)},
                                            {test::spoon("spoon-1", -0.05, 0.2, 2.2)}});
  const Detection d = detectItems(shoot(truth, 3));
  expectMatches(truth, d);
  EXPECT_TRUE(d.unexplained.empty()) << d.unexplained.front().description;
  for (const DetectedItem& it : d.items) {
    EXPECT_GT(it.confidence, 0.5) << it.item.id;
    if (it.item.kind == Kind::Utensil) {
      ASSERT_TRUE(it.grasp_point.has_value());
      // The highest point lies on the axis, near the middle, about 15 mm up.
      EXPECT_LT(std::hypot(it.grasp_point->x() - it.item.x, it.grasp_point->y() - it.item.y), 0.03);
      EXPECT_NEAR(it.grasp_point->z(), 0.015, 0.004);
    } else {
      EXPECT_NEAR(it.radius, dishDimensions(it.item, defaultCell().tableware).rim_radius, 0.004);
    }
  }
}

TEST_F(ItemDetectorTest, TellsNestedStacksFromTheirRimHeights) {
  const TableState truth =
      test::tableWith({{test::bowl("bowl-1", -0.2, 0.1), test::bowl("bowl-2", -0.2, 0.1),
                        test::bowl("bowl-3", -0.2, 0.1)},
                       {test::bowl("bowl-4", 0.15, 0.12), test::cup("cup-1", 0.15, 0.12)},
                       {test::cup("cup-2", 0.1, -0.15), test::cup("cup-3", 0.1, -0.15)},
                       {test::bowl("bowl-5", -0.2, -0.16), test::bowl("bowl-6", -0.2, -0.16),
                        test::cup("cup-4", -0.2, -0.16)}});
  const Detection d = detectItems(shoot(truth, 4));
  EXPECT_EQ(stackAt(d, -0.2, 0.1), "bowl+bowl+bowl");
  EXPECT_EQ(stackAt(d, 0.15, 0.12), "bowl+cup");
  EXPECT_EQ(stackAt(d, 0.1, -0.15), "cup+cup");
  EXPECT_EQ(stackAt(d, -0.2, -0.16), "bowl+bowl+cup");
  expectMatches(truth, d);
}

TEST_F(ItemDetectorTest, FindsUtensilsLyingInDishes) {
  const TableState truth =
      test::tableWith({{test::bowl("bowl-1", -0.15, 0.1), test::fork("fork-1", -0.15, 0.1, 0.3),
                        test::spoon("spoon-1", -0.15, 0.1, 1.9)},
                       {test::cup("cup-1", 0.18, 0.1), test::spoon("spoon-2", 0.18, 0.1, 2.6)},
                       {test::bowl("bowl-2", 0.0, -0.15), test::cup("cup-2", 0.0, -0.15),
                        test::fork("fork-2", 0.0, -0.15, 1.0)}});
  const Detection d = detectItems(shoot(truth, 5));
  // Kinds and order bottom to top.
  const auto kinds = [&](double x, double y) {
    std::string s = stackAt(d, x, y);
    for (const char* v : {"fork", "spoon"}) {
      for (auto at = s.find(v); at != std::string::npos; at = s.find(v))
        s.replace(at, std::string(v).size(), "utensil");
    }
    return s;
  };
  EXPECT_EQ(kinds(-0.15, 0.1), "bowl+utensil+utensil");
  EXPECT_EQ(kinds(0.18, 0.1), "cup+utensil");
  EXPECT_EQ(kinds(0.0, -0.15), "bowl+cup+utensil");
  // The camera's pixels see between the fork's tines even in a bowl.
  EXPECT_EQ(stackAt(d, -0.15, 0.1), "bowl+fork+spoon");
  EXPECT_EQ(stackAt(d, 0.18, 0.1), "cup+spoon");
  EXPECT_EQ(stackAt(d, 0.0, -0.15), "bowl+cup+fork");
  for (const DetectedItem& it : d.items) {
    if (it.item.kind != Kind::Utensil) continue;
    double best = std::numbers::pi;
    for (const Item& t : truth.allItems()) {
      if (t.kind == Kind::Utensil && distance(t.centre(), it.item.centre()) < 0.005)
        best = std::min(best, axisError(t.theta, it.item.theta));
    }
    EXPECT_LT(best, 3.0 * std::numbers::pi / 180.0) << it.item.id;
  }
}

TEST_F(ItemDetectorTest, CrossedUtensilsAreAStackAndParallelOnesTwoItems) {
  // Two forks crossing at one centre lie one on the other; two spoons side by side after a pull
  // (5 mm apart) are two.
  const TableState truth = test::tableWith(
      {{test::fork("fork-1", -0.1, 0.05, 0.2), test::fork("fork-2", -0.1, 0.05, 1.7)},
       {test::spoon("spoon-1", 0.15, -0.1, 1.2)},
       {test::spoon("spoon-2", 0.15 - 0.023 * std::sin(1.2), -0.1 + 0.023 * std::cos(1.2), 1.2)}});
  const Detection d = detectItems(shoot(truth, 6));
  EXPECT_EQ(stackAt(d, -0.1, 0.05), "fork+fork");
  expectMatches(truth, d);
  EXPECT_EQ(d.state.stacks().size(), 3u);
}

TEST_F(ItemDetectorTest, ReportsWhatItCannotExplain) {
  // A 6 x 6 cm block 40 mm high painted into the depth of an empty table: no rim, not a utensil.
  RgbdFrame frame = shoot(test::tableWith({{test::cup("cup-1", -0.2, -0.1)}}), 7);
  for (double x = 0.1; x < 0.16; x += 0.0005) {
    for (double y = 0.05; y < 0.11; y += 0.0005) {
      const Eigen::Vector2d px = test::predictedPixel(frame, Eigen::Vector3d(x, y, 0.04));
      const int u = test::nearest(px.x());
      const int v = test::nearest(px.y());
      if (test::inside(frame, u, v))
        frame.depth_mm[test::pixelIndex(frame, u, v)] =
            static_cast<std::uint16_t>(test::kCameraHeightMm - 40.0);
    }
  }
  const Detection d = detectItems(frame);
  ASSERT_EQ(d.items.size(), 1u);
  EXPECT_EQ(d.items[0].item.kind, Kind::Cup);
  ASSERT_EQ(d.unexplained.size(), 1u);
  const UnexplainedBlob& blob = d.unexplained[0];
  EXPECT_NE(blob.description.find("no known kind"), std::string::npos) << blob.description;
  EXPECT_NE(blob.description.find("(0.13"), std::string::npos) << blob.description;
  EXPECT_NE(blob.description.find("40 mm high"), std::string::npos) << blob.description;
  // Where it is, for the console to mark it.
  EXPECT_NEAR(blob.centre.x(), 0.13, 0.01);
  EXPECT_NEAR(blob.centre.y(), 0.08, 0.01);
  EXPECT_NEAR(blob.top, 0.040, 0.004);
  EXPECT_GT(blob.area, 4e-4);
}

TEST_F(ItemDetectorTest, DetectsWhatTheCameraDeviceCaptures) {
  const TableState truth =
      test::tableWith({{test::bowl("bowl-1", 0.1, 0.1), test::cup("cup-1", 0.1, 0.1)}});
  TwinCamera device(scene(), camera(), 12);
  device.setTruth(truth);
  RgbdFrame frame;
  ASSERT_TRUE(device.capture(frame, std::chrono::milliseconds(2000)));
  expectMatches(truth, detectItems(frame));
}

TEST_F(ItemDetectorTest, AnEmptyTableHasNothing) {
  const Detection d = detectItems(shoot(test::tableWith({})));
  EXPECT_TRUE(d.items.empty());
  EXPECT_TRUE(d.unexplained.empty());
  EXPECT_TRUE(d.state.empty());
}

TEST_F(ItemDetectorTest, TheDetectedStateRoundTripsThroughASceneFile) {
  const TableState truth =
      test::tableWith({{test::bowl("bowl-1", -0.1, 0.0), test::fork("fork-1", -0.1, 0.0, 0.5)},
                       {test::cup("cup-1", 0.2, 0.1)}});
  Detection d = detectItems(shoot(truth, 8));
  nameByKind(d);
  const SceneDocument back = parseScene(serializeScene(d.state), "detected");
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(back.state.stacks(), d.state.stacks());
  EXPECT_TRUE(back.state.locate("bowl-1").has_value());
  EXPECT_TRUE(back.state.locate("cup-1").has_value());
}

// Tracking between actions: what the last action was planned to do is where each item is looked
// for.
TEST_F(ItemDetectorTest, KeepsIdsAcrossAPullAndAStack) {
  const PlanningModel& model = defaultPlanningModel();
  TableState truth = test::tableWith({{test::bowl("bowl-1", -0.15, 0.05)},
                                      {test::bowl("bowl-2", 0.12, 0.08)},
                                      {test::cup("cup-1", 0.1, -0.17)}});
  const TrackResult first =
      trackItems(TableState(defaultCell().table), detectItems(shoot(truth, 9)).state);
  ASSERT_EQ(first.appeared.size(), 3u);
  TableState seen = first.state;
  const auto id_near = [&](const TableState& s, double x, double y) {
    for (const Item& it : s.allItems()) {
      if (distance(it.centre(), Vec2{x, y}) < 0.01) return it.id;
    }
    return std::string("none");
  };
  const std::string left = id_near(seen, -0.15, 0.05);
  const std::string right = id_near(seen, 0.12, 0.08);
  const std::string cup = id_near(seen, 0.1, -0.17);

  // Pull the left bowl to the right one, in perceived and in true terms alike.
  const auto stack_of = [](const TableState& s, const std::string& id) {
    return s.locate(id)->stack;
  };
  const Result<Pull> pull = planPull(seen, stack_of(seen, left), stack_of(seen, right), model);
  ASSERT_TRUE(pull) << pull.reason;
  const Result<Pull> true_pull =
      planPull(truth, stack_of(truth, "bowl-1"), stack_of(truth, "bowl-2"), model);
  ASSERT_TRUE(true_pull);
  truth = applyNominal(truth, *true_pull.value);
  const TrackResult after_pull =
      trackItems(applyNominal(seen, *pull.value), detectItems(shoot(truth, 10)).state);
  EXPECT_TRUE(after_pull.appeared.empty());
  EXPECT_TRUE(after_pull.vanished.empty());
  EXPECT_TRUE(after_pull.moved.empty());  // it is where the pull was planned to leave it
  const Item& pulled = after_pull.state.item(*after_pull.state.locate(left));
  EXPECT_LT(distance(pulled.centre(), Vec2{-0.15, 0.05} + pull.value->displacement), 0.004);
  seen = after_pull.state;

  // Stack the cup into the pulled bowl: it keeps its id and stands in it.
  const Result<StackMove> stack =
      planStack(seen, *seen.locate(cup), stack_of(seen, left), 0.0, model);
  ASSERT_TRUE(stack) << stack.reason;
  const Result<StackMove> true_stack =
      planStack(truth, *truth.locate("cup-1"), stack_of(truth, "bowl-1"), 0.0, model);
  ASSERT_TRUE(true_stack);
  truth = applyNominal(truth, *true_stack.value);
  const TrackResult after_stack =
      trackItems(applyNominal(seen, *stack.value), detectItems(shoot(truth, 11)).state);
  EXPECT_TRUE(after_stack.appeared.empty());
  EXPECT_TRUE(after_stack.vanished.empty());
  const auto at = after_stack.state.locate(cup);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->level, 1u);
  EXPECT_EQ(after_stack.state.stack(at->stack).bottom().id, left);
}

}  // namespace
}  // namespace busboy
