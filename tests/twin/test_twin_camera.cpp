// The twin's Camera device: frames of the truth the world set, with that truth attached.
#include "twin_camera.h"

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
  ASSERT_TRUE(device.capture(frame));
  ASSERT_TRUE(frame.truth.has_value());
  EXPECT_EQ(*frame.truth, state);
  // The cup's floor is seen at the image centre, the bare table beside it.
  const Eigen::Vector2d centre = test::predictedPixel(frame, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(centre.x()), test::nearest(centre.y())), 825.0, 3.0);
  const Eigen::Vector2d beside = test::predictedPixel(frame, Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(beside.x()), test::nearest(beside.y())), 830.0, 3.0);
  // An emptied table shows no cup.
  device.setTruth(test::tableWith({}));
  ASSERT_TRUE(device.capture(frame));
  EXPECT_NEAR(test::depthAt(frame, test::nearest(centre.x()), test::nearest(centre.y())), 830.0, 3.0);
}

}  // namespace
}  // namespace busboy
