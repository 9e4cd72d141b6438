// The 2F-85's counts as metres between two measured ends: both ways, clipped beyond the ends,
// and ends that cannot be a clean measurement refused with the value named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "refusal.h"
#include "robotiq/robotiq_calibration.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

RobotiqStatus at(std::uint8_t position,
                 GripperObjectStatus object = GripperObjectStatus::AtPosition) {
  RobotiqStatus s;
  s.activated = true;
  s.go_to = true;
  s.activation = RobotiqActivation::Active;
  s.object = object;
  s.position = position;
  return s;
}

TEST(RobotiqCalibration, NominalEndsAreTheS85Map) {
  const auto c = RobotiqCalibration::nominal();
  EXPECT_EQ(c.openCount(), 3);
  EXPECT_EQ(c.closedCount(), 230);
  EXPECT_DOUBLE_EQ(c.stroke(), 0.085);
  // width = 0.085 * (230 - gPO) / 227
  EXPECT_DOUBLE_EQ(c.widthAt(3), 0.085);
  EXPECT_DOUBLE_EQ(c.widthAt(230), 0.0);
  EXPECT_DOUBLE_EQ(c.widthAt(0xBD), 0.085 * (230 - 189) / 227.0);
  EXPECT_NEAR(c.metresPerCount(), 0.000374, 1e-6);
  // Beyond the ends: clipped, as a full-open request can report a count below the open end.
  EXPECT_DOUBLE_EQ(c.widthAt(0), 0.085);
  EXPECT_DOUBLE_EQ(c.widthAt(255), 0.0);
}

TEST(RobotiqCalibration, BothWays) {
  const RobotiqCalibration c(13, 227);
  EXPECT_EQ(c.countFor(0.085), 13);
  EXPECT_EQ(c.countFor(0.0), 227);
  EXPECT_EQ(c.countFor(0.0425), 120);  // the middle of 13..227
  for (int count = 13; count <= 227; ++count) {
    EXPECT_EQ(c.countFor(c.widthAt(count)), count) << count;
  }
  // An opening between counts comes back within half a count.
  EXPECT_LE(std::abs(c.widthAt(c.countFor(0.05)) - 0.05), c.metresPerCount() / 2);
}

TEST(RobotiqCalibration, FromMeasuredStatus) {
  const auto c = RobotiqCalibration::fromStatus(at(0x0D), at(228));
  EXPECT_EQ(c.openCount(), 13);
  EXPECT_EQ(c.closedCount(), 228);
  EXPECT_THAT(test::refusalOf<std::invalid_argument>([] {
                RobotiqCalibration::fromStatus(at(0x0D),
                                               at(189, GripperObjectStatus::StoppedClosing));
              }),
              HasSubstr("Robotiq calibration: closed end (count 189): fingers"));
  auto inactive = at(13);
  inactive.activation = RobotiqActivation::Reset;
  EXPECT_THAT(test::refusalOf<std::invalid_argument>(
                  [&] { RobotiqCalibration::fromStatus(inactive, at(228)); }),
              HasSubstr("Robotiq calibration: open end (count 13): gripper reset, not active"));
  auto fault = at(228);
  fault.fault = 0x0E;
  EXPECT_THAT(test::refusalOf<std::invalid_argument>(
                  [&] { RobotiqCalibration::fromStatus(at(13), fault); }),
              HasSubstr("closed end (count 228): fault 0x0E over-current"));
}

TEST(RobotiqCalibration, BadEndsAreRefused) {
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(-1, 230); }),
            "Robotiq calibration: open count -1 is not 0..255");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(3, 256); }),
            "Robotiq calibration: closed count 256 is not 0..255");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(80, 230); }),
            "Robotiq calibration: open count 80 is above 50: the fingers did not open fully");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(3, 120); }),
            "Robotiq calibration: closed count 120 is only 117 counts from the open count 3 (at "
            "least 150): the "
            "fingers met something or did not close");
  EXPECT_THAT(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(230, 3); }),
              HasSubstr("open count 230 is above 50"));
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(3, 230, 0.0); }),
            "Robotiq calibration: stroke 0 m is not in (0, 0.15] m");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(3, 230, 85.0); }),
            "Robotiq calibration: stroke 85 m is not in (0, 0.15] m");
  EXPECT_THAT(
      test::refusalOf<std::invalid_argument>([] { RobotiqCalibration(3, 230, std::nan("")); }),
      HasSubstr("stroke nan m"));
}

TEST(RobotiqCalibration, BadInputsAreRefused) {
  const auto c = RobotiqCalibration::nominal();
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([&] { c.countFor(0.09); }),
            "Robotiq opening 0.09 m is not in [0, 0.085] m");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([&] { c.countFor(-0.001); }),
            "Robotiq opening -0.001 m is not in [0, 0.085] m");
  EXPECT_THAT(test::refusalOf<std::invalid_argument>([&] { c.countFor(std::nan("")); }),
              HasSubstr("Robotiq opening nan m"));
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([&] { c.widthAt(256); }),
            "Robotiq position count 256 is not 0..255");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([&] { c.widthAt(-1); }),
            "Robotiq position count -1 is not 0..255");
}

TEST(RobotiqCalibration, SpeedAndForceCounts) {
  EXPECT_EQ(robotiqSpeedCount(0.02), 0);
  EXPECT_EQ(robotiqSpeedCount(0.15), 255);
  EXPECT_EQ(robotiqSpeedCount(0.085), 128);  // 127.5 rounds up
  EXPECT_EQ(robotiqForceCount(20.0), 0);
  EXPECT_EQ(robotiqForceCount(235.0), 255);
  EXPECT_EQ(robotiqForceCount(100.0), 95);  // 80 / 215 * 255 = 94.9
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { robotiqSpeedCount(0.25); }),
            "Robotiq speed 0.25 m/s is not in [0.02, 0.15] m/s");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { robotiqSpeedCount(0.0); }),
            "Robotiq speed 0 m/s is not in [0.02, 0.15] m/s");
  EXPECT_EQ(test::refusalOf<std::invalid_argument>([] { robotiqForceCount(300.0); }),
            "Robotiq force 300 N is not in [20, 235] N");
  EXPECT_THAT(test::refusalOf<std::invalid_argument>([] { robotiqForceCount(std::nan("")); }),
              HasSubstr("Robotiq force nan N"));
}

}  // namespace
}  // namespace busboy
