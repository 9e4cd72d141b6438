// The primary interface's packages: URCL's version message vector parsed and written again to the
// byte, the robot state's mode, joint and kinematics sub-packages round trip with unknown ones
// skipped, key messages, a stream split at any byte, and corrupt packages refused by name.
#include "primary/primary_packages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace busboy {
namespace {

using ::testing::HasSubstr;

Bytes withText(Bytes b, const std::string& text) {
  b.insert(b.end(), text.begin(), text.end());
  return b;
}

// URCL's test vector of a 5.24 controller (ur-robotiq-protocols.md 4.1).
Bytes urclVersion() {
  Bytes b = withText({0x00, 0x00, 0x00, 0x37, 0x14, 0, 0, 0, 0, 0, 0, 0, 0, 0xFE, 0x03, 0x09},
                     "URControl");
  b.insert(b.end(), {0x05, 0x18, 0, 0, 0, 0, 0, 0, 0, 0});
  return withText(b, "04-10-2025, 00:25:33");
}

TEST(PrimaryPackages, TheVersionMessageOfURCLsVectorReadsAndWritesBack) {
  const Bytes b = urclVersion();
  ASSERT_EQ(b.size(), 0x37u);
  EXPECT_EQ(robotMessageType(b), 3);
  const VersionMessage v = parseVersion(b);
  EXPECT_EQ(v.source, -2);
  EXPECT_EQ(v.project, "URControl");
  EXPECT_EQ(v.major, 5);
  EXPECT_EQ(v.minor, 24);
  EXPECT_EQ(v.build_date, "04-10-2025, 00:25:33");
  EXPECT_EQ(serializeVersion(v), b);
}

TEST(PrimaryPackages, RobotStateSubPackagesRoundTripAndOthersAreSkipped) {
  RobotModeData mode;
  mode.timestamp = 123456789;
  mode.real_robot_connected = mode.real_robot_enabled = mode.robot_power_on = true;
  mode.protective_stopped = true;
  mode.robot_mode = 7;
  mode.target_speed_fraction = 0.3;
  mode.speed_scaling = 1.0;
  JointData joints{};
  for (std::size_t i = 0; i < 6; ++i)
    joints[i] = JointState{0.1 * double(i), 0.2, -0.5, 1.5f, 48.0f, 30.0f, 35.0f, 253};
  KinematicsInfo k;
  k.checksum = {1, 2, 3, 4, 5, 6};
  k.dh_a = {0, -0.42500012, -0.39225, 0, 0, 0};
  k.dh_d = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  k.calibration_status = 2;
  Bytes b = serializeRobotState(&mode, &joints, &k);
  EXPECT_EQ(b.size(), 5u + 47u + (5u + 41u * 6u) + (5u + 24u + 192u + 4u));
  // An unknown sub-package (subtype 3, 10 bytes) in the middle.
  const Bytes unknown = {0, 0, 0, 10, 3, 1, 2, 3, 4, 5};
  b.insert(b.begin() + 5 + 47, unknown.begin(), unknown.end());
  const auto size = static_cast<std::uint32_t>(b.size());
  b[0] = static_cast<std::uint8_t>(size >> 24);
  b[1] = static_cast<std::uint8_t>(size >> 16);
  b[2] = static_cast<std::uint8_t>(size >> 8);
  b[3] = static_cast<std::uint8_t>(size);
  const RobotState s = parseRobotState(b);
  ASSERT_TRUE(s.mode && s.joints && s.kinematics);
  EXPECT_EQ(*s.mode, mode);
  EXPECT_EQ(*s.joints, joints);
  EXPECT_EQ(*s.kinematics, k);
  EXPECT_EQ(s.skipped, 1);
}

TEST(PrimaryPackages, KeyMessagesNameTheProgram) {
  const KeyMessage m{42, -2, 0, 0, "PROGRAM_XXX_STARTED", "busboy_move_17"};
  const KeyMessage back = parseKey(serializeKey(m));
  EXPECT_EQ(back, m);
  EXPECT_EQ(robotMessageType(serializeKey(m)), 7);
  EXPECT_THROW(parseVersion(serializeKey(m)), ProtocolError);
}

TEST(PrimaryPackages, CorruptPackagesAreRefusedByName) {
  Bytes b = urclVersion();
  b.pop_back();
  try {
    parseVersion(b);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(), HasSubstr("primary version message: size field 55 but 54 bytes"));
  }
  RobotModeData mode;
  Bytes state = serializeRobotState(&mode, nullptr, nullptr);
  state[8] = 200;  // the mode sub-package claims more bytes than there are
  try {
    parseRobotState(state);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sub-package 0 of size 200 does not fit"));
  }
}

TEST(PrimaryPackages, AStreamSplitsIntoPackagesWhereverItIsCut) {
  const Bytes version = urclVersion();
  const Bytes key = serializeKey(KeyMessage{1, 0, 0, 0, "PROGRAM_XXX_STOPPED", "p"});
  Bytes both = version;
  both.insert(both.end(), key.begin(), key.end());
  for (std::size_t cut = 0; cut <= both.size(); cut += 7) {
    PrimaryStream stream;
    stream.feed(Bytes(both.begin(), both.begin() + static_cast<std::ptrdiff_t>(cut)));
    std::vector<Bytes> got;
    while (auto p = stream.next()) got.push_back(*p);
    stream.feed(Bytes(both.begin() + static_cast<std::ptrdiff_t>(cut), both.end()));
    while (auto p = stream.next()) got.push_back(*p);
    ASSERT_EQ(got.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(got[0], version);
    EXPECT_EQ(got[1], key);
  }
  PrimaryStream bad;
  bad.feed({0x7F, 0, 0, 0, 16});
  EXPECT_THROW(bad.next(), ProtocolError);
}

}  // namespace
}  // namespace busboy
