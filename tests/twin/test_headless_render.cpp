// Headless rendering: an EGL context with no X server, the offscreen renderer's read-back, the
// pinhole projection against the intrinsics' own projection, depth linearisation, and the
// simulated D455's depth of the bare table with and without noise, and its determinism.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <osg/Group>
#include <string>
#include <utility>
#include <vector>

#include "offscreen_renderer.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

using test::depthAt;
using test::depthStats;
using test::kCameraHeightMm;

// With DISPLAY unset (as on a headless build machine) a context is still made: EGL on the
// surfaceless platform never talks to an X server.
TEST(HeadlessGl, MakesAContextWithoutAnXServer) {
  const char* display = std::getenv("DISPLAY");
  const bool had_display = display != nullptr;
  const std::string saved = had_display ? display : "";
  ::unsetenv("DISPLAY");
  const HeadlessGl gl;
  if (had_display) ::setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_NO_THROW(gl.makeCurrent());
  EXPECT_FALSE(gl.renderer().empty());
  EXPECT_NE(gl.renderer(), "unknown");
}

TEST(OffscreenRenderer, AnEmptySceneReadsBackTheClearColourAndFarDepth) {
  OffscreenRenderer renderer(64, 48);
  renderer.setClearColour(0.2f, 0.4f, 0.6f);
  osg::ref_ptr<osg::Group> empty = new osg::Group;
  const RenderedImage image =
      renderer.render(empty.get(), osg::Matrixd::identity(),
                      pinholeProjection(64, 48, 50.0, 50.0, 31.5, 23.5, 0.1, 3.0));
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  ASSERT_EQ(image.color.size(), 64u * 48u * 3u);
  ASSERT_EQ(image.depth.size(), 64u * 48u);
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    ASSERT_NEAR(image.color[3 * i], 51, 1) << "pixel " << i;
    ASSERT_NEAR(image.color[3 * i + 1], 102, 1) << "pixel " << i;
    ASSERT_NEAR(image.color[3 * i + 2], 153, 1) << "pixel " << i;
    ASSERT_EQ(image.depth[i], 1.0f) << "pixel " << i;
  }
}

// The console's twin reads back colour only, straight into its own image: rows top first,
// `row_stride` apart, the padding between them untouched; depth is not read.
TEST(OffscreenRenderer, AColourOnlyRendererWritesIntoTheCallersRows) {
  OffscreenRenderer renderer(64, 48, OffscreenRenderer::Readback::Colour);
  renderer.setClearColour(0.2f, 0.4f, 0.6f);
  osg::ref_ptr<osg::Group> empty = new osg::Group;
  const osg::Matrixd projection = pinholeProjection(64, 48, 50.0, 50.0, 31.5, 23.5, 0.1, 3.0);
  EXPECT_TRUE(renderer.render(empty.get(), osg::Matrixd::identity(), projection).depth.empty());

  const std::size_t stride = 64 * 3 + 5;
  std::vector<std::uint8_t> rows(stride * 48, 7);
  renderer.renderColourInto(empty.get(), osg::Matrixd::identity(), projection, rows.data(), stride);
  for (std::size_t r = 0; r < 48; ++r) {
    for (std::size_t c = 0; c < 64; ++c) {
      ASSERT_NEAR(rows[r * stride + 3 * c], 51, 1) << "row " << r << ", column " << c;
      ASSERT_NEAR(rows[r * stride + 3 * c + 2], 153, 1) << "row " << r << ", column " << c;
    }
    for (std::size_t p = std::size_t{64} * 3; p < stride; ++p)
      ASSERT_EQ(rows[r * stride + p], 7) << "row " << r;
  }
  EXPECT_THAT(
      [&] {
        renderer.renderColourInto(empty.get(), osg::Matrixd::identity(), projection, rows.data(),
                                  100);
      },
      testing::ThrowsMessage<TwinError>(testing::HasSubstr("rows of at least 192 bytes, got 100")));
}

TEST(OffscreenRenderer, RejectsAnEmptyImageSize) {
  EXPECT_THROW(OffscreenRenderer(0, 48), TwinError);
  EXPECT_THROW(OffscreenRenderer(64, -1), TwinError);
}

// The GL projection maps a point to the same pixel (pixel-centre coordinates, rows from the top)
// as projectToPixel does, for the camera's view matrix and intrinsics.
TEST(PinholeProjection, AgreesWithTheIntrinsicsProjection) {
  const CameraIntrinsics k{};
  const Eigen::Isometry3d pose = overheadCameraPose(defaultCell());
  const osg::Matrixd view_projection =
      opticalViewMatrix(pose) *
      pinholeProjection(k.width, k.height, k.fx, k.fy, k.cx, k.cy, 0.1, 3.0);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.39, 0.305, 0.0),
        Eigen::Vector3d(-0.39, -0.305, 0.09), Eigen::Vector3d(0.2, -0.1, 0.5),
        Eigen::Vector3d(-0.6, 0.3, -0.76)}) {
    const osg::Vec4d clip = osg::Vec4d(p.x(), p.y(), p.z(), 1.0) * view_projection;
    const double window_x = (clip.x() / clip.w() + 1.0) * 0.5 * k.width;
    const double window_y = (clip.y() / clip.w() + 1.0) * 0.5 * k.height;
    const auto expected = projectToPixel(k, pose, p);
    ASSERT_TRUE(expected.has_value());
    EXPECT_NEAR(window_x - 0.5, expected->x(), 1e-6) << p.transpose();
    EXPECT_NEAR(k.height - window_y - 0.5, expected->y(), 1e-6) << p.transpose();
    // The window depth linearises back to the distance along the optical axis.
    const double window_depth = (clip.z() / clip.w() + 1.0) * 0.5;
    EXPECT_NEAR(linearDepth(static_cast<float>(window_depth), 0.1, 3.0),
                pose.translation().z() - p.z(), 1e-5);
  }
}

TEST(LinearDepth, MapsTheDepthRangeToTheNearAndFarPlanes) {
  EXPECT_NEAR(linearDepth(0.0f, 0.1, 3.0), 0.1, 1e-9);
  EXPECT_NEAR(linearDepth(1.0f, 0.1, 3.0), 3.0, 1e-6);
  EXPECT_LT(linearDepth(0.5f, 0.1, 3.0), linearDepth(0.9f, 0.1, 3.0));
}

class BareTable : public test::TwinTest {};

// Patches of bare table, clear of the arm parked at home (which shows at the bottom edge).
constexpr int kPatches[][2] = {{643, 361}, {420, 200}, {880, 180}, {430, 520}, {760, 440}};

TEST_F(BareTable, DepthIsTheCameraHeightWithoutNoise) {
  const RgbdFrame f = shoot(TableState(defaultCell().table));
  for (const auto& [u, v] : kPatches) {
    const auto s = depthStats(f, u, v, 15, kCameraHeightMm, [](int, int) { return true; });
    ASSERT_EQ(s.count, 31 * 31);
    EXPECT_LE(s.worst, 2.0) << "patch at " << u << ", " << v << ": mean " << s.mean;
  }
}

TEST_F(BareTable, NoisyDepthAveragesToTheCameraHeightWithAboutAMillimetreRms) {
  camera().setNoise(CameraNoise{});
  const RgbdFrame f = shoot(TableState(defaultCell().table), 11);
  for (const auto& [u, v] : kPatches) {
    const auto s = depthStats(f, u, v, 20, kCameraHeightMm, [](int, int) { return true; });
    EXPECT_NEAR(s.mean, kCameraHeightMm, 2.0) << "patch at " << u << ", " << v;
    EXPECT_GT(s.rms_spread, 0.3) << "patch at " << u << ", " << v;
    EXPECT_LT(s.rms_spread, 2.0) << "patch at " << u << ", " << v;
  }
}

// The table top is flat and white (0.96), seen square-on by the camera on its axis: points placed
// mirror-symmetrically about the centre read the same, bright, and the top is even.
TEST_F(BareTable, TheWhiteTableTopIsEvenlyLit) {
  const RgbdFrame f = shoot(TableState(defaultCell().table));
  const auto luma = [&](double x, double y) {
    const Eigen::Vector2d p = test::predictedPixel(f, {x, y, 0.0});
    double sum = 0.0;
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du)
        sum += test::lumaAt(f, test::nearest(p.x()) + du, test::nearest(p.y()) + dv);
    return sum / 25.0;
  };
  const double centre = luma(0.0, 0.0);
  EXPECT_GT(centre, 150.0);
  for (const auto& [x, y] : {std::pair{0.3, 0.22}, std::pair{0.15, 0.1}}) {
    const double l[] = {luma(x, y), luma(-x, y), luma(-x, -y), luma(x, -y)};
    SCOPED_TRACE(::testing::Message()
                 << "luma at (+-" << x << ", +-" << y << "): " << l[0] << ", " << l[1] << ", "
                 << l[2] << ", " << l[3] << "; centre " << centre);
    EXPECT_LT(*std::max_element(l, l + 4) - *std::min_element(l, l + 4), 6.0);
    EXPECT_GT(*std::min_element(l, l + 4), 150.0);
  }
}

// The arm parked at home (above the bin, "out of the camera's view" says cell_motion.h) hides no
// part of the table top: every pixel whose ray meets the table reads the table's depth.
TEST_F(BareTable, TheArmAtHomeHidesNoPartOfTheTable) {
  const RgbdFrame f = shoot(TableState(defaultCell().table));
  const TableSize& table = defaultCell().table;
  int on_table = 0;
  int hidden = 0;
  Eigen::AlignedBox2d region;  // of the hidden part of the table top
  double nearest_mm = kCameraHeightMm;
  for (int v = 0; v < f.intrinsics.height; ++v) {
    for (int u = 0; u < f.intrinsics.width; ++u) {
      const Eigen::Vector3d p = test::rayAtHeight(f, u, v, 0.0);
      if (std::abs(p.x()) > table.x / 2 - 0.002 || std::abs(p.y()) > table.y / 2 - 0.002) continue;
      ++on_table;
      if (std::abs(depthAt(f, u, v) - kCameraHeightMm) <= 2.0) continue;
      ++hidden;
      region.extend(p.head<2>());
      nearest_mm = std::min(nearest_mm, depthAt(f, u, v));
    }
  }
  EXPECT_GT(on_table, 250000);
  EXPECT_EQ(hidden, 0) << hidden << " of " << on_table << " table pixels are hidden, over x in ["
                       << region.min().x() << ", " << region.max().x() << "], y in ["
                       << region.min().y() << ", " << region.max().y()
                       << "] of the table, by something as near as " << nearest_mm
                       << " mm to the camera";
}

// A second distance checks the linearisation: the floor's top (0.76 m below the table top),
// seen past the table's left edge.
TEST_F(BareTable, TheFloorBeyondTheTableIsAtItsDepth) {
  const RgbdFrame f = shoot(TableState(defaultCell().table));
  const auto s =
      depthStats(f, 150, 361, 20, kCameraHeightMm + 760.0, [](int, int) { return true; });
  EXPECT_LE(s.worst, 3.0) << "mean " << s.mean;
}

TEST_F(BareTable, SameSeedSameFrameDifferentSeedDifferentNoise) {
  camera().setNoise(CameraNoise{});
  const TableState state = test::tableWith({{test::cup("cup-1", 0.1, 0.05)}});
  const RgbdFrame a = shoot(state, 42);
  const RgbdFrame b = shoot(state, 42);
  const RgbdFrame c = shoot(state, 43);
  EXPECT_TRUE(a.depth_mm == b.depth_mm);
  EXPECT_TRUE(a.color == b.color);
  std::size_t depth_differs = 0;
  for (std::size_t i = 0; i < a.depth_mm.size(); ++i)
    depth_differs += a.depth_mm[i] != c.depth_mm[i] ? 1 : 0;
  EXPECT_GT(depth_differs, a.depth_mm.size() / 4);
  EXPECT_FALSE(a.color == c.color);
  // And noise off is noise off: no seed changes a noise-free frame.
  camera().setNoise(CameraNoise{false});
  EXPECT_TRUE(shoot(state, 1).depth_mm == shoot(state, 2).depth_mm);
}

TEST_F(BareTable, ColourNoiseIsMild) {
  const RgbdFrame clean = shoot(TableState(defaultCell().table));
  camera().setNoise(CameraNoise{});
  const RgbdFrame noisy = shoot(TableState(defaultCell().table), 5);
  double sum2 = 0.0;
  int n = 0;
  for (int v = 340; v < 380; ++v) {
    for (int u = 620; u < 660; ++u) {
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t i = 3 * test::pixelIndex(clean, u, v) + c;
        const double d = double(noisy.color[i]) - double(clean.color[i]);
        sum2 += d * d;
        ++n;
      }
    }
  }
  const double rms = std::sqrt(sum2 / n);
  EXPECT_GT(rms, 1.0);
  EXPECT_LT(rms, 3.0);
}

// Where nothing is drawn there is no reading: depth 0. A small camera looking up from above the
// cell sees nothing at all.
TEST_F(BareTable, NothingInViewGivesNoDepthReading) {
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation() = Eigen::Vector3d(0.0, 0.0, 1.2);
  SimulatedCamera sky(CameraIntrinsics{160, 90, 80.0, 80.0, 79.5, 44.5}, up, CameraNoise{});
  Rng rng(3);
  const RgbdFrame f = sky.capture(scene(), rng);
  ASSERT_EQ(f.depth_mm.size(), 160u * 90u);
  EXPECT_TRUE(
      std::all_of(f.depth_mm.begin(), f.depth_mm.end(), [](std::uint16_t d) { return d == 0; }));
  // The overhead camera, looking down from the same spot, reads the table.
  const RgbdFrame down = shoot(TableState(defaultCell().table));
  EXPECT_NEAR(depthAt(down, 643, 361), kCameraHeightMm, 2.0);
}

}  // namespace
}  // namespace busboy
