// RobotiqGripper over RobotiqModbusLink (libmodbus, RTU) against the emulator's gripper on a
// pseudo-terminal (gripper_modbus_pty.h): the same driver as over the socket, so activation, a
// grasp on an item and the status read; also the frames libmodbus does not send (an exception
// for a wrong address, silence for a bad CRC) written straight to the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <memory>
#include <thread>

#include "emulator/emulated_gripper.h"
#include "emulator/gripper_modbus_pty.h"
#include "robotiq/robotiq_gripper.h"
#include "robotiq/robotiq_modbus_link.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

class RobotiqGripperModbus : public ::testing::Test {
 protected:
  void SetUp() override {
    RobotiqModbusLinkOpened o = RobotiqModbusLink::open(pty.slavePath());
    ASSERT_TRUE(o.result) << o.result.message;
    link = o.link.get();
    gripper = std::make_unique<RobotiqGripper>(std::move(o.link));
  }

  EmulatedGripper emulated{EmulatedGripper::Options{1000.0}};
  GripperModbusPty pty{emulated};
  std::unique_ptr<RobotiqGripper> gripper;
  RobotiqModbusLink* link = nullptr;  // owned by the gripper
};

TEST_F(RobotiqGripperModbus, ActivatesGraspsAnItemAndReadsTheStatus) {
  EXPECT_EQ(gripper->link().describe(), "Modbus RTU " + pty.slavePath());
  EXPECT_EQ(gripper->state().status, DeviceStatus::NotReady);
  const DeviceResult activated = gripper->activate();
  ASSERT_TRUE(activated) << activated.message;
  EXPECT_TRUE(gripper->state().active);
  const DeviceResult moved =
      gripper->moveTo(0.03, kRobotiq2F85MaxSpeed, 100.0, FingerWait::UntilStopped, {});
  ASSERT_TRUE(moved) << moved.message;
  const GripperState s = gripper->state();
  EXPECT_TRUE(s.holding());
  EXPECT_EQ(s.status, DeviceStatus::Ok);
  EXPECT_NEAR(s.width, 0.026, RobotiqCalibration::nominal().metresPerCount());
  // The link reads all three status registers: the echo and the position match the emulator's.
  RobotiqStatus raw;
  ASSERT_TRUE(link->read(raw));
  EXPECT_EQ(raw, emulated.status());
  EXPECT_EQ(raw.requested_position, RobotiqCalibration::nominal().countFor(0.026));
  EXPECT_GT(pty.framesAnswered(), 3u);
}

TEST_F(RobotiqGripperModbus, CalibrationOverModbus) {
  ASSERT_TRUE(gripper->activate());
  const RobotiqCalibrationResult c = gripper->calibrate();
  ASSERT_TRUE(c.result) << c.result.message;
  EXPECT_EQ(c.calibration->openCount(), 3);
  EXPECT_EQ(c.calibration->closedCount(), 230);
}

TEST(RobotiqModbusLink, MissingDeviceIsNotConnectedNamingIt) {
  const RobotiqModbusLinkOpened o = RobotiqModbusLink::open("/dev/busboy-no-such-tty");
  EXPECT_EQ(o.result.status, DeviceStatus::NotConnected);
  EXPECT_THAT(o.result.message, HasSubstr("/dev/busboy-no-such-tty"));
  EXPECT_EQ(o.link, nullptr);
}

// Raw frames on the line, as a bus analyser would send them.
class RawLine {
 public:
  explicit RawLine(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_NOCTTY)) {}
  RawLine(const RawLine&) = delete;
  RawLine& operator=(const RawLine&) = delete;
  RawLine(RawLine&&) = delete;
  RawLine& operator=(RawLine&&) = delete;
  ~RawLine() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool open() const { return fd_ >= 0; }
  // Sends `frame`, then gathers what comes back until 200 ms pass without a byte.
  Bytes exchange(const Bytes& frame) {
    if (::write(fd_, frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) return {};
    Bytes got;
    for (int i = 0; i < 100; ++i) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) break;
      std::uint8_t b[64];
      const ssize_t n = ::read(fd_, b, sizeof b);
      if (n <= 0) break;
      got.insert(got.end(), b, b + n);
    }
    return got;
  }

 private:
  int fd_;
};

TEST(GripperModbusPty, AnswersExceptionsAndStaysSilentOnBadFrames) {
  EmulatedGripper emulated(EmulatedGripper::Options{1000.0});
  GripperModbusPty pty(emulated);
  RawLine line(pty.slavePath());
  ASSERT_TRUE(line.open());
  // The manual's read of the status register (FC04): not activated, 0x00.
  EXPECT_EQ(line.exchange({0x09, 0x04, 0x07, 0xD0, 0x00, 0x01, 0x30, 0x0F}),
            encodeReadReply(9, ModbusFunction::ReadInputRegisters, std::vector<std::uint16_t>{0}));
  // The manual's "set rACT": acknowledged, and the emulator activates.
  EXPECT_EQ(line.exchange({0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x01, 0x00, 0x00, 0x00, 0x00,
                           0x00, 0x72, 0xE1}),
            (Bytes{0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x01, 0x30}));
  EXPECT_TRUE(emulated.lastRequest().activate);
  // A read at another address: exception 0x02.
  Bytes wrong = encodeStatusRequestFrame(1);
  wrong[3] = 0xD8;
  const std::uint16_t crc = crc16Modbus(std::span(wrong).first(6));
  wrong[6] = static_cast<std::uint8_t>(crc & 0xFF);
  wrong[7] = static_cast<std::uint8_t>(crc >> 8);
  EXPECT_EQ(line.exchange(wrong),
            encodeExceptionReply(9, 0x04, ModbusException::IllegalDataAddress));
  // A bad CRC and another slave: silence.
  EXPECT_TRUE(line.exchange({0x09, 0x04, 0x07, 0xD0, 0x00, 0x01, 0x30, 0x0E}).empty());
  EXPECT_TRUE(
      line.exchange(encodeStatusRequestFrame(1, ModbusFunction::ReadInputRegisters, 7)).empty());
  EXPECT_EQ(pty.framesIgnored(), 2u);
  EXPECT_EQ(pty.exceptionsSent(), 1u);
}

}  // namespace
}  // namespace busboy
