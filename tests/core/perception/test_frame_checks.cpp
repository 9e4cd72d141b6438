// Frames that cannot be a view of the table are refused with a message that says what is wrong.
#include <gtest/gtest.h>

#include "perception/item_detector.h"

namespace busboy {
namespace {

// A frame of the bare table seen straight down from 0.83 m: every pixel 830 mm deep.
RgbdFrame bareTable() {
  RgbdFrame f;
  f.camera_to_table = overheadCameraPose();
  const std::size_t pixels =
      static_cast<std::size_t>(f.intrinsics.width) * static_cast<std::size_t>(f.intrinsics.height);
  f.depth_mm.assign(pixels, 830);
  f.color.assign(3 * pixels, 200);
  return f;
}

std::string errorOf(const RgbdFrame& f) {
  try {
    (void)detectItems(f);
  } catch (const FrameError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FrameChecks, ABareTableHasNothingOnIt) {
  const Detection d = detectItems(bareTable());
  EXPECT_TRUE(d.items.empty());
  EXPECT_TRUE(d.unexplained.empty());
}

TEST(FrameChecks, DepthOfTheWrongSize) {
  RgbdFrame f = bareTable();
  f.depth_mm.resize(640 * 480);
  EXPECT_EQ(errorOf(f), "frame: the depth image has 307200 pixels, the intrinsics say 1280 x 720");
}

TEST(FrameChecks, ColourOfTheWrongSize) {
  RgbdFrame f = bareTable();
  f.color.resize(100);
  EXPECT_EQ(errorOf(f),
            "frame: the colour image has 100 bytes, an RGB 1280 x 720 image has 2764800");
}

TEST(FrameChecks, NoDepthAtAll) {
  RgbdFrame f = bareTable();
  std::fill(f.depth_mm.begin(), f.depth_mm.end(), 0);
  EXPECT_EQ(errorOf(f), "frame: no depth reading at all");
}

TEST(FrameChecks, IntrinsicsThatDoNotFitTheImage) {
  RgbdFrame f = bareTable();
  f.intrinsics.cx = 2000.0;
  EXPECT_EQ(errorOf(f),
            "frame: the principal point (2000.0, 361.0) lies outside the 1280 x 720 image");
  f = bareTable();
  f.intrinsics.fy = 0.0;
  EXPECT_EQ(errorOf(f), "frame: the intrinsics need a positive width, height, fx and fy");
}

TEST(FrameChecks, ACameraPoseThatDoesNotLookAtTheTable) {
  RgbdFrame f = bareTable();
  f.camera_to_table.translation().x() +=
      2.0;  // the pose is 2 m off: the points fall beside the table
  EXPECT_EQ(
      errorOf(f),
      "frame: the depth sees 0% of the table: is camera_to_table the camera's pose in the table frame?");
}

}  // namespace
}  // namespace busboy
