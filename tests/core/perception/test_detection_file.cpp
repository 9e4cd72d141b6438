// Detections as the run log keeps them: stacks, the detector's measures and the unexplained
// blobs come back as written, even where a scene file's placement rules would refuse them.
#include "perception/detection_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/scene_file.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

TEST(DetectionFile, ADetectionRoundTrips) {
  Detection d;
  d.state = generateScene(Tier::Two, 3);
  for (const Stack& s : d.state.stacks()) {
    for (const Item& it : s.items) {
      DetectedItem di{it, 0.93, it.kind == Kind::Utensil ? 0.81 : 0.0, 0.0451, 0.16, std::nullopt};
      if (it.kind == Kind::Utensil) di.grasp_point = Eigen::Vector3d(it.x, it.y, 0.014);
      d.items.push_back(di);
    }
  }
  d.unexplained.push_back(UnexplainedBlob{{0.1, -0.2}, 0.012, 9e-4, "blob at (0.100, -0.200)"});
  const Detection back = detectionFromText(detectionToText(d), "frame 3");
  EXPECT_TRUE(back.state == d.state);
  ASSERT_EQ(back.items.size(), d.items.size());
  for (const DetectedItem& b : back.items) {
    const auto same = std::find_if(d.items.begin(), d.items.end(),
                                   [&](const DetectedItem& x) { return x.item.id == b.item.id; });
    ASSERT_NE(same, d.items.end());
    EXPECT_EQ(b.item, same->item);
    EXPECT_DOUBLE_EQ(b.confidence, 0.93);
    EXPECT_DOUBLE_EQ(b.radius, 0.0451);
    EXPECT_EQ(b.grasp_point.has_value(), same->grasp_point.has_value());
  }
  ASSERT_EQ(back.unexplained.size(), 1u);
  EXPECT_EQ(back.unexplained[0].description, "blob at (0.100, -0.200)");
  EXPECT_DOUBLE_EQ(back.unexplained[0].area, 9e-4);
}

TEST(DetectionFile, OverlappingStacksAsSeenAreKept) {
  Detection d;
  d.state = TableState(TableSize{},
                       {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, 0.0, 0.0, 0.0}}},
                        Stack{{Item{"cup-2", Kind::Cup, UtensilVariant::None, 0.03, 0.0, 0.0}}}});
  EXPECT_THROW(parseScene(detectionToText(d), "as a scene"),
               SceneError);  // a scene file may not overlap
  EXPECT_EQ(detectionFromText(detectionToText(d), "frame").state.itemCount(), 2u);
}

TEST(DetectionFile, ABrokenDetectionNamesItsField) {
  try {
    detectionFromText(
        R"({"format": "busboy-scene", "items": [{"id": "x", "kind": "plate", "x": 0, "y": 0}]})",
        "frame 2");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("frame 2: items[0].kind"));
  }
  EXPECT_THROW(detectionFromText("not json", "f"), SceneError);
}

}  // namespace
}  // namespace busboy
