// The simulated D455's active-stereo artefacts: each one on synthetic views where its effect can be
// computed, and in rendered frames where the cell shows it (the occlusion band on the left of a
// cup, no reading on a fork's metal at the set rate, the colour camera's offset); then the
// detector on frames with all of them, a utensil whose depth is mostly gone included.
#include "d455_artifacts.h"

#include <cmath>
#include <set>

#include "perception/detection_score.h"
#include "perception/item_detector.h"
#include "twin_test_support.h"
#include "utensil_shapes.h"

namespace busboy {
namespace {

using test::TwinTest;

// Every artefact off; a test switches on the one it looks at.
D455Artifacts none() {
  D455Artifacts a;
  a.enabled = true;
  a.occlusion = false;
  a.align_to_colour = false;
  a.subpixel_step = 0.0;
  a.flying_rate = 0.0;
  a.metal_dropout = 0.0;
  a.dark_dropout = 0.0;
  a.steep_start = a.steep_full = 10.0;
  a.thin_width = 0;
  return a;
}

// A small synthetic view: a plane at `z` everywhere, no metal, white colour.
struct Synthetic {
  CameraIntrinsics k{120, 80, 645.7, 644.8, 60.0, 40.0};
  std::vector<std::uint8_t> colour = std::vector<std::uint8_t>(120 * 80 * 3, 220);
  StereoViews views(double z) const {
    StereoViews v;
    v.intrinsics = k;
    v.depth_z.assign(static_cast<std::size_t>(k.width * k.height), static_cast<float>(z));
    v.metal.assign(v.depth_z.size(), 0);
    v.colour = &colour;
    return v;
  }
  std::size_t at(int u, int v) const { return static_cast<std::size_t>(v * k.width + u); }
};

TEST(D455Artifacts, DisparityComesInSubpixelStepsSoDepthIsQuantisedFarAway) {
  D455Artifacts a = none();
  a.subpixel_step = 1.0 / 32.0;
  Synthetic s;
  StereoViews views = s.views(3.0);
  for (int u = 0; u < s.k.width; ++u) {
    for (int v = 0; v < s.k.height; ++v)
      views.depth_z[s.at(u, v)] = static_cast<float>(2.5 + 0.001 * (u + v * s.k.width) / 10.0);
  }
  const std::vector<std::uint16_t> mm = applyD455Artifacts(a, views, 0.0, 1);
  const double fb = s.k.fx * a.baseline;
  std::set<std::uint16_t> levels(mm.begin(), mm.end());
  // Every reading is fx * b / (k / 32) for a whole k, to the millimetre.
  for (const std::uint16_t d : levels) {
    const double steps = fb / (d * 0.001) / a.subpixel_step;
    EXPECT_NEAR(steps, std::round(steps), steps * 0.00051 / (d * 0.001)) << d << " mm";
  }
  // 0.96 m of depth in about 4 mm steps at 3 m: far fewer levels than millimetres.
  EXPECT_LT(levels.size(), 400u);
  EXPECT_GT(levels.size(), 100u);
}

TEST(D455Artifacts, TheColourCameraOffsetLeavesTheLeftColumnsWithoutDepthAfterAlign) {
  D455Artifacts a = none();
  a.align_to_colour = true;
  Synthetic s;
  const std::vector<std::uint16_t> mm = applyD455Artifacts(a, s.views(0.83), 0.0, 1);
  // The colour camera sits 59 mm to the left: depth moves fx * 0.059 / 0.83 = 45.9 px right.
  int empty_columns = 0;
  while (empty_columns < s.k.width && mm[s.at(empty_columns, 40)] == 0) ++empty_columns;
  EXPECT_NEAR(empty_columns, 46, 1);
  EXPECT_EQ(mm[s.at(s.k.width - 1, 40)], 830);
}

TEST(D455Artifacts, PixelsOnADepthEdgeBlendTheTwoDepths) {
  D455Artifacts a = none();
  a.flying_rate = 1.0;
  Synthetic s;
  StereoViews views = s.views(0.80);
  for (int v = 0; v < s.k.height; ++v) {
    for (int u = 60; u < s.k.width; ++u) views.depth_z[s.at(u, v)] = 0.70f;
  }
  const std::vector<std::uint16_t> mm = applyD455Artifacts(a, views, 0.0, 7);
  int blended = 0;
  for (int v = 0; v < s.k.height; ++v) {
    for (const int u : {59, 60}) blended += mm[s.at(u, v)] > 701 && mm[s.at(u, v)] < 799;
    EXPECT_EQ(mm[s.at(30, v)], 800);
    EXPECT_EQ(mm[s.at(90, v)], 700);
  }
  EXPECT_GT(blended, s.k.height);  // most of the 2 * 80 edge pixels, uniform blends
}

TEST(D455Artifacts, MetalNarrowerThanTheMatchingWindowGivesNoReading) {
  D455Artifacts a = none();
  a.thin_width = 3;
  Synthetic s;
  StereoViews views = s.views(0.83);
  for (int v = 10; v < 70; ++v) {
    for (const int u : {20, 21}) views.metal[s.at(u, v)] = 1;   // a 2-px tine
    for (int u = 50; u < 58; ++u) views.metal[s.at(u, v)] = 1;  // an 8-px handle
  }
  const std::vector<std::uint16_t> mm = applyD455Artifacts(a, views, 0.0, 1);
  for (int v = 10; v < 70; ++v) {
    EXPECT_EQ(mm[s.at(20, v)], 0);
    EXPECT_EQ(mm[s.at(21, v)], 0);
    EXPECT_EQ(mm[s.at(54, v)], 830);
  }
}

TEST(D455Artifacts, DarkAndSteepSurfacesLoseReadings) {
  Synthetic s;
  D455Artifacts dark = none();
  dark.dark_dropout = 0.5;
  std::fill(s.colour.begin(), s.colour.end(), 30);
  std::vector<std::uint16_t> mm = applyD455Artifacts(dark, s.views(0.83), 0.0, 3);
  const auto lost = [&] {
    return static_cast<double>(std::count(mm.begin(), mm.end(), 0)) /
           static_cast<double>(mm.size());
  };
  EXPECT_NEAR(lost(), 0.5, 0.12);
  // A plane turned 80 degrees from the view: past steep_start, mostly lost.
  D455Artifacts steep = none();
  steep.steep_start = 1.22;
  steep.steep_full = 1.48;
  Synthetic plain;
  StereoViews views = plain.views(0.83);
  for (int v = 0; v < plain.k.height; ++v) {
    for (int u = 0; u < plain.k.width; ++u) {
      // z grows with u: dz/dx = tan(80 deg) along the optical x.
      const double x = (u - plain.k.cx) / plain.k.fx;
      views.depth_z[plain.at(u, v)] = static_cast<float>(0.83 / (1.0 - x * std::tan(1.396)));
    }
  }
  mm = applyD455Artifacts(steep, views, 0.0, 3);
  EXPECT_GT(lost(), 0.15);
  EXPECT_LT(lost(), 0.9);
}

TEST(D455Artifacts, UnknownNamesAreRefusedAndEveryNameSwitchesOff) {
  D455Artifacts a;
  for (const std::string_view name : d455ArtifactNames()) EXPECT_NO_THROW(switchOff(a, name));
  EXPECT_FALSE(a.occlusion);
  EXPECT_FALSE(a.align_to_colour);
  EXPECT_EQ(a.metal_dropout, 0.0);
  EXPECT_EQ(a.thin_width, 0);
  EXPECT_THROW(switchOff(a, "glare"), std::invalid_argument);
}

class RenderedArtifactsTest : public TwinTest {
 protected:
  void TearDown() override {
    camera().setArtifacts(D455Artifacts{});
    scene().setUtensilShapeSeed(0);
  }
};

TEST_F(RenderedArtifactsTest, ACupCastsItsOcclusionBandOnTheLeftAsWideAsItsDisparityJump) {
  D455Artifacts a = none();
  a.occlusion = true;
  camera().setArtifacts(a);
  const RgbdFrame f = shoot(test::tableWith({{test::cup("c", 0.0, 0.0)}}));
  const int v = test::nearest(f.intrinsics.cy);
  // The cup's outer edge along the centre row: the first and last pixels nearer than the table.
  int left = -1, right = -1;
  for (int u = 0; u < f.intrinsics.width; ++u) {
    if (test::depthAt(f, u, v) > 0 && test::depthAt(f, u, v) < 820) {
      if (left < 0) left = u;
      right = u;
    }
  }
  ASSERT_GT(left, 0);
  int band = 0;
  while (left - 1 - band >= 0 && test::depthAt(f, left - 1 - band, v) == 0) ++band;
  // The lip at 0.74 m against the table at 0.83 m: fx * b * (1/0.74 - 1/0.83) = 8.9 px.
  const double expected = f.intrinsics.fx * a.baseline * (1.0 / (0.83 - 0.09) - 1.0 / 0.83);
  EXPECT_NEAR(band, expected, 1.5);
  EXPECT_NE(test::depthAt(f, right + 1, v), 0) << "no band on the right";
}

TEST_F(RenderedArtifactsTest, AForksMetalLosesItsReadingsAtTheSetRate) {
  const TableState table = test::tableWith({{test::fork("f", 0.05, 0.02, 0.3)}});
  const RgbdFrame ideal = shoot(table);
  D455Artifacts a = none();
  a.metal_dropout = 0.35;
  camera().setArtifacts(a);
  const RgbdFrame f = shoot(table, 9);
  int metal = 0;
  int lost = 0;
  // The fork's pixels: within 0.1 m of its centre, standing 4 mm and more above the table.
  const Eigen::Vector2d centre = test::predictedPixel(ideal, Eigen::Vector3d(0.05, 0.02, 0.0));
  const int reach = test::nearest(0.1 * ideal.intrinsics.fx / 0.83);
  for (int v = test::nearest(centre.y()) - reach; v <= test::nearest(centre.y()) + reach; ++v) {
    for (int u = test::nearest(centre.x()) - reach; u <= test::nearest(centre.x()) + reach; ++u) {
      const double d = test::depthAt(ideal, u, v);
      if (d == 0 || d > 826) continue;
      ++metal;
      lost += test::depthAt(f, u, v) == 0;
    }
  }
  ASSERT_GT(metal, 500);
  EXPECT_NEAR(lost / static_cast<double>(metal), 0.35, 0.1);
  // The table around it keeps every reading.
  EXPECT_EQ(test::depthAt(f, 100, 100), test::depthAt(ideal, 100, 100));
}

TEST_F(RenderedArtifactsTest, TheDetectorFindsEveryItemThroughAllTheArtifactsAndVariedCutlery) {
  camera().setArtifacts([] {
    D455Artifacts a;
    a.enabled = true;
    return a;
  }());
  camera().setNoise(CameraNoise{true});
  scene().setUtensilShapeSeed(11);
  const TableState table =
      test::tableWith({{test::bowl("b1", -0.2, 0.1), test::fork("f1", -0.2, 0.1, 0.4)},
                       {test::cup("c1", 0.15, -0.12)},
                       {test::bowl("b2", 0.2, 0.12), test::cup("c2", 0.2, 0.12)},
                       {test::fork("f2", -0.05, -0.15, 1.2)},
                       {test::spoon("s1", 0.05, 0.1, -0.3)},
                       {test::spoon("s2", -0.28, -0.16, 0.1)}});
  const Detection d = detectItems(shoot(table, 5));
  const DetectionScore s = scoreDetection(table, d.state);
  EXPECT_EQ(s.matched, s.true_items);
  EXPECT_EQ(s.detected_items, s.true_items);
  EXPECT_EQ(s.kind_right, s.true_items);
  EXPECT_EQ(s.stacks_right, s.true_stacks);
  EXPECT_EQ(s.variant_right, s.variant_items);
  // Centres within the benchmark's figures: a mean of at most 3 mm, none a utensil's width off.
  double sum = 0.0;
  for (const double e : s.centre_errors) {
    EXPECT_LT(e, 0.012);
    sum += e;
  }
  EXPECT_LT(sum / static_cast<double>(s.centre_errors.size()), 0.003);
}

TEST_F(RenderedArtifactsTest, AUtensilWhoseDepthIsMostlyGoneIsFoundFromColour) {
  D455Artifacts a;
  a.enabled = true;
  a.metal_dropout = 0.9;
  camera().setArtifacts(a);
  const TableState table =
      test::tableWith({{test::fork("f", -0.1, 0.05, 0.7)}, {test::spoon("s", 0.12, -0.08, 2.0)}});
  const RgbdFrame f = shoot(table, 4);
  const Detection d = detectItems(f);
  const DetectionScore s = scoreDetection(table, d.state);
  EXPECT_EQ(s.matched, 2);
  EXPECT_EQ(s.detected_items, 2);
  EXPECT_EQ(s.variant_right, 2);
  for (const double e : s.centre_errors) EXPECT_LT(e, 0.005);
}

TEST(UtensilShapes, ShapesVaryBySeedAndItemAndSeedZeroKeepsThePlainMesh) {
  EXPECT_EQ(utensilShape("fork", "fork-1", 0).mesh, "fork");
  EXPECT_EQ(utensilShape("fork", "fork-1", 0).length, kUtensilMeshLength);
  std::set<std::string> meshes;
  for (int i = 0; i < 60; ++i) {
    const UtensilShape s = utensilShape("spoon", "spoon-" + std::to_string(i), 3);
    EXPECT_GE(s.length, kShortestUtensil);
    EXPECT_LE(s.length, kLongestUtensil);
    meshes.insert(s.mesh);
    EXPECT_EQ(s.mesh, utensilShape("spoon", "spoon-" + std::to_string(i), 3).mesh)
        << "the same item keeps its shape";
  }
  EXPECT_EQ(meshes, (std::set<std::string>{"spoon", "spoon_flat", "spoon_neck"}));
}

}  // namespace
}  // namespace busboy
