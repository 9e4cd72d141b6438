// The twin's Camera device: frames of the truth the world set, stamped; injected faults.
#include "twin_camera.h"

#include <gmock/gmock.h>

#include "perception/item_detector.h"
#include "twin_test_support.h"

namespace busboy {
namespace {

using test::TwinTest;

class TwinCameraTest : public TwinTest {};

TEST_F(TwinCameraTest, CapturesTheTruthItWasGiven) {
  TwinCamera device(scene(), camera(), 7);
  EXPECT_EQ(device.intrinsics(), CameraIntrinsics{});
  EXPECT_EQ(device.status(), DeviceStatus::Ok);
  const TableState state = test::tableWith({{test::cup("cup-1", 0.0, 0.0)}});
  device.setTruth(state);
  RgbdFrame frame;
  const auto before = std::chrono::steady_clock::now();
  ASSERT_TRUE(device.capture(frame, std::chrono::milliseconds(2000)));
  EXPECT_GE(frame.captured_at, before);
  EXPECT_LE(frame.captured_at, std::chrono::steady_clock::now());
  // The cup's floor is seen at the image centre, the bare table beside it.
  const Eigen::Vector2d centre = test::predictedPixel(frame, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(centre.x()), test::nearest(centre.y())), 825.0,
              3.0);
  const Eigen::Vector2d beside = test::predictedPixel(frame, Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(beside.x()), test::nearest(beside.y())), 830.0,
              3.0);
  // An emptied table shows no cup.
  device.setTruth(test::tableWith({}));
  ASSERT_TRUE(device.capture(frame, std::chrono::milliseconds(2000)));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(centre.x()), test::nearest(centre.y())), 830.0,
              3.0);
}

TEST_F(TwinCameraTest, AnInjectedFaultFailsEveryCaptureUntilReset) {
  TwinCamera device(scene(), camera(), 7);
  device.injectFault(DeviceStatus::Timeout);
  RgbdFrame frame;
  const DeviceResult r = device.capture(frame, std::chrono::milliseconds(250));
  EXPECT_EQ(r.status, DeviceStatus::Timeout);
  EXPECT_EQ(r.message, "no frame within 250 ms");
  EXPECT_EQ(device.status(), DeviceStatus::Timeout);
  device.injectFault(DeviceStatus::ConnectionLost);
  EXPECT_EQ(device.capture(frame, std::chrono::milliseconds(250)).status,
            DeviceStatus::ConnectionLost);
  ASSERT_TRUE(device.resetFault());
  EXPECT_TRUE(device.capture(frame, std::chrono::milliseconds(250)));
}

TEST_F(TwinCameraTest, ACorruptedFrameIsDeliveredAndTheDetectorRefusesItThenFramesAreWholeAgain) {
  TwinCamera device(scene(), camera(), 7);
  device.setTruth(test::tableWith({}));
  device.corruptNextFrames(1);
  RgbdFrame frame;
  ASSERT_TRUE(device.capture(frame, std::chrono::milliseconds(250)));  // the transfer "succeeded"
  const std::size_t pixels = static_cast<std::size_t>(frame.intrinsics.width) *
                             static_cast<std::size_t>(frame.intrinsics.height);
  EXPECT_EQ(frame.depth_mm.size(), pixels / 2);
  try {
    (void)detectItems(frame, defaultCell());
    FAIL() << "a frame cut short was detected";
  } catch (const FrameError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the depth image has " + std::to_string(pixels / 2) +
                                               " pixels"));
  }
  ASSERT_TRUE(device.capture(frame, std::chrono::milliseconds(250)));
  EXPECT_EQ(frame.depth_mm.size(), pixels);
  EXPECT_THROW(device.corruptNextFrames(-1), std::logic_error);
}

}  // namespace
}  // namespace busboy
