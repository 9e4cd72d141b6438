// The ChArUco board's image and the camera's pose from one synthetic frame of it: the board's
// image warped into a virtual D455 by the homography of the table plane, supersampled so its
// edges are anti-aliased like a camera's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "../../support/perturbed_pose.h"
#include "calibration/camera_calibration.h"
#include "calibration/charuco_board.h"
#include "common/rng.h"

namespace busboy {
namespace {

constexpr int kSupersample = 3;
constexpr double kBoardPixelsPerMetre = 100 / 0.065;  // 100 pixels per square of the default board

// The frame a distortion-free camera at `camera_to_table` takes of `board` on a light grey table.
RgbdFrame syntheticFrame(const CharucoBoardSpec& board, const Eigen::Isometry3d& camera_to_table,
                         double noise_sigma = 0.0, std::uint64_t seed = 1) {
  const BoardImage image = renderCharucoBoard(board, kBoardPixelsPerMetre);
  const cv::Mat source(image.height, image.width, CV_8UC1,
                       const_cast<std::uint8_t*>(image.grey.data()));
  const CameraIntrinsics k;
  const double s = kSupersample;
  // Pixel-centre coordinates: the supersampled pixel grid's centres sit at (u + 0.5) s - 0.5.
  const cv::Matx33d camera(k.fx * s, 0, (k.cx + 0.5) * s - 0.5, 0, k.fy * s, (k.cy + 0.5) * s - 0.5,
                           0, 0, 1);
  const Eigen::Isometry3d board_to_camera = camera_to_table.inverse() * board.board_to_table;
  const Eigen::Matrix3d r = board_to_camera.linear();
  const Eigen::Vector3d t = board_to_camera.translation();
  const cv::Matx33d plane(r(0, 0), r(0, 1), t.x(), r(1, 0), r(1, 1), t.y(), r(2, 0), r(2, 1),
                          t.z());
  const double m = 1.0 / image.pixels_per_metre;
  const cv::Matx33d board_pixel_to_metres(m, 0, 0.5 * m, 0, m, 0.5 * m, 0, 0, 1);
  cv::Mat big;
  cv::warpPerspective(source, big, cv::Mat(camera * plane * board_pixel_to_metres),
                      cv::Size(k.width * kSupersample, k.height * kSupersample), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(235));
  cv::Mat grey;
  cv::resize(big, grey, cv::Size(k.width, k.height), 0, 0, cv::INTER_AREA);
  RgbdFrame frame;
  frame.intrinsics = k;
  frame.color.resize(static_cast<std::size_t>(k.width) * k.height * 3);
  Rng rng(seed);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double level =
          grey.at<std::uint8_t>(v, u) + (noise_sigma > 0 ? rng.normal(0, noise_sigma) : 0.0);
      const auto c = static_cast<std::uint8_t>(std::clamp(level + 0.5, 0.0, 255.0));
      const std::size_t i = 3 * (static_cast<std::size_t>(v) * k.width + u);
      frame.color[i] = frame.color[i + 1] = frame.color[i + 2] = c;
    }
  }
  return frame;
}

using test::perturbed;

double angleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

TEST(CharucoBoard, ImageCoversTheBoardInWholeSquares) {
  const CharucoBoardSpec board;
  const BoardImage image = renderCharucoBoard(board, 1000.0);  // 65 pixels per square
  EXPECT_EQ(image.width, 9 * 65);
  EXPECT_EQ(image.height, 7 * 65);
  EXPECT_DOUBLE_EQ(image.pixels_per_metre, 1000.0);
  ASSERT_EQ(image.grey.size(), static_cast<std::size_t>(image.width * image.height));
  // OpenCV 4.6 draws square (0, 0), at the origin, black; its neighbour along x holds marker 0
  // on white.
  EXPECT_EQ(image.grey[5 * image.width + 5], 0);
  EXPECT_EQ(image.grey[2 * image.width + 65 + 2], 255);
  EXPECT_EQ(image.grey[64 * image.width + 64], 0);
  EXPECT_EQ(image.grey[64 * image.width + 65], 255);
}

TEST(CharucoBoard, CornersAndDefaultPose) {
  const CharucoBoardSpec board;
  EXPECT_EQ(board.cornerCount(), 48);
  EXPECT_LT((cornerInBoard(board, 9) - Eigen::Vector3d(0.13, 0.13, 0.0)).norm(), 1e-12);
  // Centred: the board's middle at the table's centre, its printed face (board -z) up.
  EXPECT_LT((board.board_to_table * Eigen::Vector3d(0.2925, 0.2275, 0.0)).norm(), 1e-12);
  EXPECT_LT(
      (board.board_to_table.linear() * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm(),
      1e-12);
  EXPECT_THROW(cornerInBoard(board, 48), std::invalid_argument);
}

TEST(CharucoBoard, RefusesABadSpecNamingTheField) {
  CharucoBoardSpec board;
  board.marker_length = 0.08;
  try {
    validateBoard(board);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("marker_length = 0.0800 m"), std::string::npos)
        << e.what();
  }
  board = CharucoBoardSpec{};
  board.dictionary = "DICT_9X9";
  EXPECT_THROW(validateBoard(board), std::invalid_argument);
  board = CharucoBoardSpec{};
  board.dictionary = "DICT_4X4_50";
  board.squares_x = 12;
  board.squares_y = 10;  // 60 white squares, 50 markers
  EXPECT_THROW(validateBoard(board), std::invalid_argument);
  EXPECT_THROW(renderCharucoBoard(CharucoBoardSpec{}, 100.0),
               std::invalid_argument);  // 7 pixels per square
}

TEST(CameraCalibration, FindsTheCameraFromTheBoardOverheadAndTilted) {
  const CharucoBoardSpec board;
  const Eigen::Isometry3d overhead = overheadCameraPose();
  const std::vector<Eigen::Isometry3d> poses{
      overhead, perturbed(overhead, {0.03, -0.02, 0.01}, {2.0, -1.5, 3.0}),
      perturbed(overhead, {-0.04, 0.03, -0.03}, {-2.5, 2.0, -1.0}),
      perturbed(overhead, {0.0, 0.1, 0.0}, {8.0, 0.0, 0.0})};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto calibration = calibrateCamera(syntheticFrame(board, poses[i]), board);
    ASSERT_TRUE(calibration.ok()) << "pose " << i << ": " << calibration.reason;
    const double position_error =
        (calibration->camera_to_table.translation() - poses[i].translation()).norm();
    const double angle_error = angleDeg(calibration->camera_to_table, poses[i]);
    EXPECT_LT(position_error, 0.0005) << "pose " << i;
    EXPECT_LT(angle_error, 0.05) << "pose " << i;
    // The last pose, 8 degrees off, sees part of the board only: that still calibrates.
    EXPECT_GE(calibration->corners_used, i + 1 == poses.size() ? 30 : board.cornerCount())
        << "pose " << i;
    EXPECT_LT(calibration->rms_reprojection_px, 0.2) << "pose " << i;
    RecordProperty("synthetic_pose" + std::to_string(i) + "_error_mm",
                   std::to_string(position_error * 1000.0));
    RecordProperty("synthetic_pose" + std::to_string(i) + "_error_deg",
                   std::to_string(angle_error));
    std::printf(
        "[ charuco  ] synthetic pose %zu: position error %.3f mm, angle error %.4f deg, RMS %.3f px\n",
        i, position_error * 1000.0, angle_error, calibration->rms_reprojection_px);
  }
}

TEST(CameraCalibration, StaysAccurateWithImageNoise) {
  const CharucoBoardSpec board;
  const Eigen::Isometry3d pose =
      perturbed(overheadCameraPose(), {0.02, 0.01, 0.0}, {1.0, 1.0, 0.0});
  const auto calibration = calibrateCamera(syntheticFrame(board, pose, 4.0, 11), board);
  ASSERT_TRUE(calibration.ok()) << calibration.reason;
  EXPECT_LT((calibration->camera_to_table.translation() - pose.translation()).norm(), 0.001);
  EXPECT_LT(angleDeg(calibration->camera_to_table, pose), 0.1);
}

TEST(CameraCalibration, RefusesAFrameWithoutTheBoard) {
  RgbdFrame frame;
  frame.color.assign(static_cast<std::size_t>(frame.intrinsics.width) * frame.intrinsics.height * 3,
                     235);
  const auto calibration = calibrateCamera(frame, CharucoBoardSpec{});
  ASSERT_FALSE(calibration.ok());
  EXPECT_NE(calibration.reason.find("the board is not seen: no marker of its 31 (DICT_5X5_100)"),
            std::string::npos)
      << calibration.reason;
}

TEST(CameraCalibration, RefusesTooFewCorners) {
  const CharucoBoardSpec board;
  RgbdFrame frame = syntheticFrame(board, overheadCameraPose());
  // Only the board's first column of squares (u < 475) left in view.
  for (std::size_t i = 0; i < frame.color.size(); ++i) {
    if ((i / 3) % static_cast<std::size_t>(frame.intrinsics.width) >= 475) frame.color[i] = 235;
  }
  const auto calibration = calibrateCamera(frame, board);
  ASSERT_FALSE(calibration.ok());
  EXPECT_NE(calibration.reason.find("too few chessboard corners"), std::string::npos)
      << calibration.reason;
  EXPECT_NE(calibration.reason.find("at least 12 are needed"), std::string::npos)
      << calibration.reason;
}

TEST(CameraCalibration, RefusesAReprojectionErrorOverTheLimit) {
  const CharucoBoardSpec board;
  CameraCalibrationOptions strict;
  strict.max_rms_px = 0.001;
  const auto calibration =
      calibrateCamera(syntheticFrame(board, overheadCameraPose(), 4.0), board, strict);
  ASSERT_FALSE(calibration.ok());
  EXPECT_NE(calibration.reason.find("RMS reprojection error"), std::string::npos)
      << calibration.reason;
  EXPECT_NE(calibration.reason.find("exceeds 0.001 px"), std::string::npos) << calibration.reason;
}

TEST(CameraCalibration, ThrowsForColourThatDoesNotMatchTheIntrinsics) {
  RgbdFrame frame;
  frame.color.assign(100, 0);
  EXPECT_THROW((void)calibrateCamera(frame, CharucoBoardSpec{}), std::invalid_argument);
}

}  // namespace
}  // namespace busboy
