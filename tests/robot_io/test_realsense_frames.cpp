// The RealSense frame pair as busboy's frame, against literal images: strides with padding, the
// depth scale, every refusal; and what a build without librealsense2 says when asked for one.
#include "realsense/realsense_frames.h"

#include <gtest/gtest.h>

#include <array>

#include "realsense/realsense_camera.h"

namespace busboy {
namespace {

CameraIntrinsics twoByTwo() { return CameraIntrinsics{2, 2, 600.0, 600.0, 1.0, 1.0}; }

TEST(RealsenseFrames, RowsArePackedPastTheirStrideAndDepthBecomesMillimetres) {
  // Colour rows of 8 bytes (6 used), depth rows of 6 bytes (4 used): the padding is dropped.
  const std::array<std::uint8_t, 16> colour{1, 2, 3, 4, 5, 6, 99, 99, 7, 8, 9, 10, 11, 12, 99, 99};
  const std::array<std::uint16_t, 6> depth{830, 0, 0xdead, 1000, 65535, 0xdead};
  RealsenseImages images{colour.data(), 8, depth.data(), 6, 0.001};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.83);
  const RgbdFrame f = frameFromRealsense(images, twoByTwo(), pose);
  EXPECT_EQ(f.color, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(f.depth_mm, (std::vector<std::uint16_t>{830, 0, 1000, 65535}));
  EXPECT_EQ(f.intrinsics, twoByTwo());
  EXPECT_TRUE(f.camera_to_table.isApprox(pose));
}

TEST(RealsenseFrames, ADepthScaleOfATenthOfAMillimetreIsRoundedToMillimetres) {
  const std::array<std::uint8_t, 12> colour{};
  const std::array<std::uint16_t, 4> depth{8304, 8305, 0, 12};
  const RgbdFrame f = frameFromRealsense({colour.data(), 6, depth.data(), 4, 0.0001}, twoByTwo(),
                                         Eigen::Isometry3d::Identity());
  EXPECT_EQ(f.depth_mm, (std::vector<std::uint16_t>{830, 831, 0, 1}));
}

TEST(RealsenseFrames, BadImagesAreRefusedSayingWhat) {
  const std::array<std::uint8_t, 12> colour{};
  const std::array<std::uint16_t, 4> depth{1, 1, 1, 1};
  const auto message = [&](RealsenseImages images) {
    try {
      frameFromRealsense(images, twoByTwo(), Eigen::Isometry3d::Identity());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({nullptr, 6, depth.data(), 4, 0.001}),
            "realsense frame: the colour or the depth image is missing");
  EXPECT_EQ(message({colour.data(), 5, depth.data(), 4, 0.001}),
            "realsense frame: colour rows of 5 bytes, 6 needed for RGB8 at width 2");
  EXPECT_EQ(message({colour.data(), 6, depth.data(), 3, 0.001}),
            "realsense frame: depth rows of 3 bytes, 4 needed for Z16 at width 2");
  EXPECT_EQ(message({colour.data(), 6, depth.data(), 4, 0.0}),
            "realsense frame: the depth scale must be positive");
  const std::array<std::uint16_t, 4> far{1, 1, 1, 60000};
  EXPECT_NE(message({colour.data(), 6, far.data(), 4, 0.01})
                .find("beyond what millimetres in 16 bits hold"),
            std::string::npos);
}

TEST(RealsenseCamera, ThisBuildSaysWhetherItHasLibrealsense) {
  const Result<std::shared_ptr<Camera>> camera = openRealsenseCamera(RealsenseOptions{});
  if (realsenseAvailable()) {
    // With the SDK but (on a test machine) no camera: refused, not thrown.
    if (!camera) {
      EXPECT_FALSE(camera.reason.empty());
    }
  } else {
    ASSERT_FALSE(camera);
    EXPECT_NE(camera.reason.find("built without librealsense2"), std::string::npos)
        << camera.reason;
  }
}

}  // namespace
}  // namespace busboy
