// The camera calibrated through the twin: the ChArUco board laid on the twin's table, rendered by
// the simulated D455 from the overhead pose and from poses a few centimetres and degrees off,
// and the camera's pose found from each frame compared with where the camera really was.
#include <cstdio>
#include <string>
#include <vector>

#include "../support/perturbed_pose.h"
#include "calibration/camera_calibration.h"
#include "charuco_texture.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

using test::perturbed;

struct PoseError {
  double position_mm = 0.0;
  double angle_deg = 0.0;
};

PoseError errorOf(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  return {1000.0 * (estimate.translation() - truth.translation()).norm(),
          Eigen::AngleAxisd(estimate.linear().transpose() * truth.linear()).angle() * 180.0 / M_PI};
}

class CharucoCalibrationTest : public test::TwinTest {
 protected:
  void SetUp() override {
    test::TwinTest::SetUp();
    scene().setTableDecal(makeCharucoBoardNode(board_));
    // The board is drawn kBoardLift above the table: that is where its face is.
    board_.board_to_table.translation().z() += kBoardLift;
  }
  void TearDown() override { scene().setTableDecal(nullptr); }

  // Calibrates from `frame`, checks it against `truth`, and logs the error under `name`.
  PoseError calibrateAndCompare(const RgbdFrame& frame, const Eigen::Isometry3d& truth,
                                const std::string& name) {
    const auto calibration = calibrateCamera(frame, board_);
    EXPECT_TRUE(calibration.ok()) << name << ": " << calibration.reason;
    if (!calibration.ok()) return {1e9, 1e9};
    const PoseError error = errorOf(calibration->camera_to_table, truth);
    RecordProperty(name + "_error_mm", std::to_string(error.position_mm));
    RecordProperty(name + "_error_deg", std::to_string(error.angle_deg));
    std::printf(
        "[ charuco  ] %-22s position error %.3f mm, angle error %.4f deg, RMS %.3f px, %d corners\n",
        name.c_str(), error.position_mm, error.angle_deg, calibration->rms_reprojection_px,
        calibration->corners_used);
    EXPECT_EQ(calibration->corners_used, board_.cornerCount()) << name;
    return error;
  }

  CharucoBoardSpec board_;
};

std::vector<Eigen::Isometry3d> perturbedPoses() {
  const Eigen::Isometry3d overhead = overheadCameraPose(defaultCell());
  return {perturbed(overhead, {0.03, -0.02, 0.01}, {2.0, -1.5, 3.0}),
          perturbed(overhead, {-0.04, 0.03, -0.03}, {-2.5, 2.0, -1.0}),
          perturbed(overhead, {0.02, 0.04, 0.02}, {1.0, 2.5, 2.0})};
}

TEST_F(CharucoCalibrationTest, TheBoardShowsBlackAndWhiteWhereItLies) {
  const RgbdFrame frame = shoot(TableState(defaultCell().table));
  // Square (0, 0) is black, its neighbour along x (holding marker 0) white around the marker.
  const Eigen::Vector3d black = board_.board_to_table * Eigen::Vector3d(0.0325, 0.0325, 0.0);
  const Eigen::Vector3d white = board_.board_to_table * Eigen::Vector3d(0.069, 0.0325, 0.0);
  const Eigen::Vector2d b = test::predictedPixel(frame, black);
  const Eigen::Vector2d w = test::predictedPixel(frame, white);
  EXPECT_LT(test::lumaAt(frame, test::nearest(b.x()), test::nearest(b.y())), 20.0);
  EXPECT_GT(test::lumaAt(frame, test::nearest(w.x()), test::nearest(w.y())), 235.0);
  // It lies on the table: depth as the table's, 0.5 mm nearer.
  EXPECT_NEAR(test::depthAt(frame, test::nearest(b.x()), test::nearest(b.y())),
              test::kCameraHeightMm, 1.0);
}

TEST_F(CharucoCalibrationTest, NoiselessFramesGiveThePoseWithinAMillimetreAndATenthOfADegree) {
  {
    const RgbdFrame frame = shoot(TableState(defaultCell().table));
    const PoseError error = calibrateAndCompare(frame, camera().pose(), "overhead");
    EXPECT_LT(error.position_mm, 1.0);
    EXPECT_LT(error.angle_deg, 0.1);
  }
  const auto poses = perturbedPoses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    SimulatedCamera shifted(CameraIntrinsics{}, poses[i], CameraNoise{false});
    Rng rng(1);
    const RgbdFrame frame = shifted.capture(scene(), rng);
    const PoseError error = calibrateAndCompare(frame, poses[i], "perturbed_" + std::to_string(i));
    EXPECT_LT(error.position_mm, 1.0) << "pose " << i;
    EXPECT_LT(error.angle_deg, 0.1) << "pose " << i;
  }
}

TEST_F(CharucoCalibrationTest, WithTheD455sNoiseTheErrorIsReported) {
  // The D455's colour noise (sigma 2 levels) on, five frames: the figures are reported; the bound
  // is the noiseless one's.
  camera().setNoise(CameraNoise{});
  PoseError worst;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RgbdFrame frame = shoot(TableState(defaultCell().table), seed);
    const PoseError error =
        calibrateAndCompare(frame, camera().pose(), "noisy_overhead_" + std::to_string(seed));
    worst.position_mm = std::max(worst.position_mm, error.position_mm);
    worst.angle_deg = std::max(worst.angle_deg, error.angle_deg);
  }
  RecordProperty("noisy_worst_error_mm", std::to_string(worst.position_mm));
  RecordProperty("noisy_worst_error_deg", std::to_string(worst.angle_deg));
  EXPECT_LT(worst.position_mm, 1.0);
  EXPECT_LT(worst.angle_deg, 0.1);
}

TEST_F(CharucoCalibrationTest, RefusesAFrameWithoutTheBoard) {
  scene().setTableDecal(nullptr);
  const RgbdFrame frame = shoot(TableState(defaultCell().table));
  const auto calibration = calibrateCamera(frame, board_);
  ASSERT_FALSE(calibration.ok());
  EXPECT_NE(calibration.reason.find("the board is not seen"), std::string::npos)
      << calibration.reason;
}

}  // namespace
}  // namespace busboy
