// Shared by the twin's tests: one cell scene and one noise-free simulated D455 per test suite
// (GL contexts are costly), the arm parked at home above the bin, and helpers to place
// tableware, read pixels and trace a pixel's ray down to a height.
#pragma once

#include "../support/temp_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cell_scene.h"
#include "common/rng.h"
#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "perception/rgbd_frame.h"
#include "simulated_camera.h"

namespace busboy::test {

inline constexpr double kCameraHeightMm = 830.0;

inline Item cup(const std::string& id, double x, double y) {
  return Item{id, Kind::Cup, UtensilVariant::None, x, y, 0.0};
}
inline Item bowl(const std::string& id, double x, double y) {
  return Item{id, Kind::Bowl, UtensilVariant::None, x, y, 0.0};
}
inline Item fork(const std::string& id, double x, double y, double theta) {
  return Item{id, Kind::Utensil, UtensilVariant::Fork, x, y, theta};
}
inline Item spoon(const std::string& id, double x, double y, double theta) {
  return Item{id, Kind::Utensil, UtensilVariant::Spoon, x, y, theta};
}

// Each stack's items bottom to top.
inline TableState tableWith(std::vector<std::vector<Item>> stacks) {
  std::vector<Stack> out;
  out.reserve(stacks.size());
  for (auto& items : stacks) out.push_back(Stack{std::move(items)});
  return TableState(defaultCell().table, std::move(out));
}

inline std::size_t pixelIndex(const RgbdFrame& f, int u, int v) {
  return static_cast<std::size_t>(v) * static_cast<std::size_t>(f.intrinsics.width) +
         static_cast<std::size_t>(u);
}
inline double depthAt(const RgbdFrame& f, int u, int v) { return f.depth_mm[pixelIndex(f, u, v)]; }
// Rec. 601 luma of a pixel, 0-255.
inline double lumaAt(const RgbdFrame& f, int u, int v) {
  const std::size_t i = 3 * pixelIndex(f, u, v);
  return 0.299 * f.color[i] + 0.587 * f.color[i + 1] + 0.114 * f.color[i + 2];
}
inline bool inside(const RgbdFrame& f, int u, int v) {
  return u >= 0 && v >= 0 && u < f.intrinsics.width && v < f.intrinsics.height;
}

// The pixel the intrinsics predict for a table point (camera in front of it).
inline Eigen::Vector2d predictedPixel(const RgbdFrame& f, const Eigen::Vector3d& point) {
  const auto p = projectToPixel(f.intrinsics, f.camera_to_table, point);
  if (!p) ADD_FAILURE() << "point behind the camera";
  return p.value_or(Eigen::Vector2d::Zero());
}
inline int nearest(double x) { return static_cast<int>(std::lround(x)); }

// Where the ray through the centre of pixel (u, v) crosses the plane z = height (table frame).
inline Eigen::Vector3d rayAtHeight(const RgbdFrame& f, double u, double v, double height) {
  const CameraIntrinsics& k = f.intrinsics;
  const Eigen::Vector3d direction =
      f.camera_to_table.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d origin = f.camera_to_table.translation();
  return origin + direction * ((height - origin.z()) / direction.z());
}
// Horizontal distance from (cx, cy) of the ray through pixel (u, v) at z = height.
inline double rayRadius(const RgbdFrame& f, int u, int v, double height, double cx, double cy) {
  const Eigen::Vector3d p = rayAtHeight(f, u, v, height);
  return std::hypot(p.x() - cx, p.y() - cy);
}

struct PixelStats {
  int count = 0;
  double mean = 0.0;
  double rms_spread = 0.0;
  double worst = 0.0;  // largest |value - expected|
};

// Statistics of depth (mm) over the pixels of a window that pass `keep(u, v)`.
template <typename Keep>
PixelStats depthStats(const RgbdFrame& f, int u0, int v0, int half, double expected, Keep&& keep) {
  PixelStats s;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int v = v0 - half; v <= v0 + half; ++v) {
    for (int u = u0 - half; u <= u0 + half; ++u) {
      if (!inside(f, u, v) || !keep(u, v)) continue;
      const double d = depthAt(f, u, v);
      ++s.count;
      sum += d;
      sum2 += d * d;
      s.worst = std::max(s.worst, std::abs(d - expected));
    }
  }
  if (s.count > 0) {
    s.mean = sum / s.count;
    s.rms_spread = std::sqrt(std::max(0.0, sum2 / s.count - s.mean * s.mean));
  }
  return s;
}

struct RimCentre {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  int chords = 0;
};

// The centre of a dish's rim: the rim, a flat ring parallel to the image, shows as a ring of
// pixels at depth_mm centred on the projection of its centre. Each row's (and column's) outermost
// rim pixels end a chord of its outer edge, whose midpoint is the centre's u (v). The inner edge
// is not used: on the side away from the camera the inner wall just below the lip reads almost
// the rim's depth and would pull a plain centroid outward by a pixel or two.
inline RimCentre rimCentre(const RgbdFrame& f, const Eigen::Vector2d& guess, int half,
                           double depth_mm) {
  const auto on_rim = [&](int u, int v) {
    return inside(f, u, v) && std::abs(depthAt(f, u, v) - depth_mm) <= 0.5;
  };
  const int u0 = nearest(guess.x());
  const int v0 = nearest(guess.y());
  double su = 0.0, sv = 0.0;
  int nu = 0, nv = 0;
  for (int t = -half; t <= half; ++t) {
    int lo_u = u0 + half + 1, hi_u = u0 - half - 1, lo_v = v0 + half + 1, hi_v = v0 - half - 1;
    for (int s = -half; s <= half; ++s) {
      if (on_rim(u0 + s, v0 + t)) lo_u = std::min(lo_u, u0 + s), hi_u = std::max(hi_u, u0 + s);
      if (on_rim(u0 + t, v0 + s)) lo_v = std::min(lo_v, v0 + s), hi_v = std::max(hi_v, v0 + s);
    }
    if (lo_u < hi_u) su += 0.5 * (lo_u + hi_u), ++nu;
    if (lo_v < hi_v) sv += 0.5 * (lo_v + hi_v), ++nv;
  }
  RimCentre c;
  c.chords = std::min(nu, nv);
  if (nu > 0 && nv > 0) c.at = Eigen::Vector2d(su / nu, sv / nv);
  return c;
}

inline UrdfRobot loadCellRobot() {
  return loadUrdfRobot(cellUrdfPath("ur5"), {resourceDirectory()});
}

class TwinTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    UrdfRobot robot = loadCellRobot();
    suite_home = std::make_unique<JointVector>(CellMotion(robot.model, defaultCell()).home());
    suite_scene = std::make_unique<CellScene>(std::move(robot), defaultCell(),
                                              resourceDirectory() / "meshes" / "tableware");
    suite_camera = std::make_unique<SimulatedCamera>(
        CameraIntrinsics{}, overheadCameraPose(defaultCell()), CameraNoise{false});
  }
  static void TearDownTestSuite() {
    suite_camera.reset();  // the context first, then the scene whose GL objects it held
    suite_scene.reset();
    suite_home.reset();
  }

 protected:
  void SetUp() override {
    ASSERT_TRUE(suite_scene && suite_camera) << "the suite's scene or camera could not be made";
    suite_camera->setNoise(CameraNoise{false});
    suite_scene->setArm(*suite_home, 0.085);
    suite_scene->setTable(TableState(defaultCell().table));
  }

  static CellScene& scene() { return *suite_scene; }
  static SimulatedCamera& camera() { return *suite_camera; }
  static const JointVector& home() { return *suite_home; }

  // The frame of `state` with the arm at home.
  static RgbdFrame shoot(const TableState& state, std::uint64_t seed = 1) {
    suite_scene->setTable(state);
    Rng rng(seed);
    return suite_camera->capture(*suite_scene, rng);
  }

 private:
  inline static std::unique_ptr<JointVector> suite_home;
  inline static std::unique_ptr<CellScene> suite_scene;
  inline static std::unique_ptr<SimulatedCamera> suite_camera;
};

}  // namespace busboy::test
