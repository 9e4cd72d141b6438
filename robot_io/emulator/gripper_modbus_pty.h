// The 2F-85's Modbus RTU side (digest 6.2, robotiq_modbus.h) as busboy's emulator plays it, on a
// pseudo-terminal: a client (libmodbus, RobotiqModbusLink) opens slavePath() as it would open
// /dev/ttyUSB0. Slave 9: a write of the three action registers at 0x03E8 goes to the
// EmulatedGripper; a read of 1..3 status registers at 0x07D0 (function 0x04 or 0x03) is answered
// from its status; any other address or function gets a Modbus exception reply; a frame with a
// bad CRC, too short, or for another slave gets nothing, as on a real bus.
//
// RTU frames are delimited by silence: bytes are gathered until the frame has the length its
// function needs (8 for a read, 9 + byte count for a write) or the line has been quiet ~3 ms.
//
// Threading: a thread of its own reads and answers, joined by the destructor within about 20 ms.
// The counters are safe from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "byte_io.h"
#include "emulator/emulated_gripper.h"

namespace busboy {

class GripperModbusPty {
 public:
  // Opens the pseudo-terminal (std::runtime_error naming the call that failed); `gripper` must
  // outlive it.
  explicit GripperModbusPty(EmulatedGripper& gripper, std::uint8_t slave = kRobotiqSlaveId);
  GripperModbusPty(const GripperModbusPty&) = delete;
  GripperModbusPty& operator=(const GripperModbusPty&) = delete;
  GripperModbusPty(GripperModbusPty&&) = delete;
  GripperModbusPty& operator=(GripperModbusPty&&) = delete;
  ~GripperModbusPty();

  const std::string& slavePath() const { return slave_path_; }  // "/dev/pts/N"
  std::uint64_t framesAnswered() const { return answered_.load(); }
  std::uint64_t exceptionsSent() const { return exceptions_.load(); }
  std::uint64_t framesIgnored() const { return ignored_.load(); }  // bad CRC, short, other slave

 private:
  void loop();
  void handle(const Bytes& frame);
  void reply(const Bytes& bytes);

  EmulatedGripper& gripper_;
  const std::uint8_t slave_;
  int master_ = -1;
  // Kept open so the master never sees a hang-up between clients (and for the raw termios).
  int slave_fd_ = -1;
  std::string slave_path_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> answered_{0};
  std::atomic<std::uint64_t> exceptions_{0};
  std::atomic<std::uint64_t> ignored_{0};
  std::thread thread_;
};

}  // namespace busboy
