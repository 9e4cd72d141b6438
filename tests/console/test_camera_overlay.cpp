// The Camera view's overlay: detections and the action on offer in the frame's pixels, and the
// hover hit-test.
#include "camera_overlay.h"

#include <gtest/gtest.h>

#include "model/stack_geometry.h"

namespace busboy {
namespace {

RgbdFrame overheadFrame() {
  RgbdFrame f;
  f.camera_to_table = overheadCameraPose();
  return f;
}

Detection cupAndFork() {
  Detection d;
  const Item cup{"det-1", Kind::Cup, UtensilVariant::None, 0.10, 0.05, 0.0};
  const Item fork{"det-2", Kind::Utensil, UtensilVariant::Fork, -0.15, -0.10, 0.3};
  d.state = TableState(TableSize{}, {Stack{{cup}}, Stack{{fork}}});
  d.items.push_back(DetectedItem{cup, 0.96, 0.0, 0.045, 0.0, std::nullopt});
  d.items.push_back(DetectedItem{fork, 0.81, 0.9, 0.0, 0.16, Eigen::Vector3d(-0.15, -0.10, 0.012)});
  return d;
}

std::size_t count(const CameraOverlay& o, OverlayShape::Type type, OverlayRole role) {
  std::size_t n = 0;
  for (const OverlayShape& s : o.shapes) n += s.type == type && s.role == role ? 1 : 0;
  return n;
}

TEST(CameraOverlay, DrawsRimsBoxesGraspPointsAndLabelsWhereTheCameraSeesThem) {
  const RgbdFrame frame = overheadFrame();
  const Detection d = cupAndFork();
  const CameraOverlay o = cameraOverlay(frame, d, nullptr, nullptr, defaultCell().tableware);
  ASSERT_EQ(o.items.size(), 2u);
  EXPECT_EQ(count(o, OverlayShape::Type::Circle, OverlayRole::Cup), 1u);
  EXPECT_EQ(count(o, OverlayShape::Type::Polygon, OverlayRole::Utensil), 1u);
  EXPECT_EQ(count(o, OverlayShape::Type::Diamond, OverlayRole::GraspPoint), 1u);
  EXPECT_EQ(count(o, OverlayShape::Type::Label, OverlayRole::Cup), 1u);
  // The cup's circle is centred on its rim's centre as the camera projects it.
  const double lip = lipHeights(d.state.stacks()[0], defaultCell().tableware)[0];
  const Eigen::Vector2d expected =
      *projectToPixel(frame.intrinsics, frame.camera_to_table, Eigen::Vector3d(0.10, 0.05, lip));
  for (const OverlayShape& s : o.shapes) {
    if (s.type != OverlayShape::Type::Circle) continue;
    EXPECT_NEAR((s.points[0] - expected).norm(), 0.0, 1e-9);
    // 45 mm at about 0.74 m from a 645 px focal length: about 39 px.
    EXPECT_NEAR(s.radius, 645.7 * 0.045 / (overheadCameraPose().translation().z() - lip), 1.0);
  }
  for (const OverlayShape& s : o.shapes) {
    if (s.type == OverlayShape::Type::Label && s.role == OverlayRole::Cup) {
      EXPECT_EQ(s.text, "det-1 cup 96%");
    }
  }
}

TEST(CameraOverlay, NamesItemsAsTheRunDoesAndHoverFindsThem) {
  const RgbdFrame frame = overheadFrame();
  const Detection d = cupAndFork();
  TableState tracked = d.state;
  const Item cup{"cup-7", Kind::Cup, UtensilVariant::None, 0.10, 0.05, 0.0};
  const Item fork{"fork-2", Kind::Utensil, UtensilVariant::Fork, -0.15, -0.10, 0.3};
  tracked = TableState(TableSize{}, {Stack{{cup}}, Stack{{fork}}});
  const CameraOverlay o = cameraOverlay(frame, d, &tracked, nullptr, defaultCell().tableware);
  const OverlayItem* hit = itemAt(o, o.items[0].pixel + Eigen::Vector2d(5.0, -3.0));
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->id, "cup-7");
  EXPECT_EQ(describe(*hit).substr(0, 26), "cup-7 (cup) at (0.100, 0.0");
  EXPECT_NE(describe(*hit).find("confidence 96%"), std::string::npos);
  EXPECT_EQ(itemAt(o, Eigen::Vector2d(5.0, 5.0)), nullptr);  // the image's corner: nothing there
  EXPECT_EQ(itemAt(o, o.items[1].pixel)->id, "fork-2");
}

TEST(CameraOverlay, TheActionOnOfferShowsJawsArrowAndTarget) {
  const RgbdFrame frame = overheadFrame();
  const Detection d = cupAndFork();
  Pull pull{"det-1", "det-2", {0.10, 0.05, 0.03}, 0.0, {-0.05, -0.02, 0.03}, 0.0, {-0.15, -0.07}};
  const Grasp grasp{{"det-1", "det-2"}, GraspPose{{-0.08, -0.05, 0.02}, 0.4}};
  const Action action = PullGrasp{pull, grasp};
  const CameraOverlay o = cameraOverlay(frame, d, nullptr, &action, defaultCell().tableware);
  EXPECT_EQ(count(o, OverlayShape::Type::Arrow, OverlayRole::Offered), 1u);
  EXPECT_EQ(count(o, OverlayShape::Type::Line, OverlayRole::Offered), 2u);  // the two finger pads
  bool labelled = false;
  for (const OverlayShape& s : o.shapes) labelled = labelled || s.text == "grasp det-1 + det-2";
  EXPECT_TRUE(labelled);
  const Action stack =
      StackMove{"det-1", "det-2", GraspPose{{0.10, 0.05, 0.03}, 0.0}, {-0.15, -0.10, 0.05}, 0.0};
  const CameraOverlay s = cameraOverlay(frame, d, nullptr, &stack, defaultCell().tableware);
  EXPECT_EQ(count(s, OverlayShape::Type::Arrow, OverlayRole::Offered), 1u);
  EXPECT_EQ(count(s, OverlayShape::Type::Circle, OverlayRole::Offered), 1u);  // the stack's target
}

TEST(CameraOverlay, MarksUnexplainedBlobs) {
  Detection d;
  d.unexplained.push_back(
      UnexplainedBlob{Eigen::Vector2d(0.2, 0.1), 0.03, 0.002, "blob at (0.200, 0.100)"});
  const CameraOverlay o =
      cameraOverlay(overheadFrame(), d, nullptr, nullptr, defaultCell().tableware);
  EXPECT_EQ(count(o, OverlayShape::Type::Circle, OverlayRole::Unexplained), 1u);
  EXPECT_EQ(count(o, OverlayShape::Type::Label, OverlayRole::Unexplained), 1u);
  EXPECT_TRUE(o.items.empty());
}

}  // namespace
}  // namespace busboy
