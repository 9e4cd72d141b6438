// RobotiqLink over Modbus RTU on a serial line (RS-485 adapter, /dev/ttyUSB0; digest 6.2) with
// libmodbus: 115200 bit/s 8N1, slave 9; a write is function 0x10 on the three action request
// registers from 0x03E8, a read is function 0x04 on the three status registers from 0x07D0.
// libmodbus sets the line's termios itself (a pseudo-terminal accepts that, so the emulator's
// gripper_modbus_pty.h stands in for the gripper).
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "robotiq/robotiq_link.h"

// libmodbus's context, by the name libmodbus gives it: its header stays out of the driver's users.
struct _modbus;  // NOLINT(bugprone-reserved-identifier)

namespace busboy {

struct RobotiqModbusLinkOptions {
  int baud = 115200;                                // bit/s
  int slave = kRobotiqSlaveId;                      // Modbus slave id
  std::chrono::milliseconds response_timeout{500};  // each request until its reply
};

class RobotiqModbusLink;

// What open() gives: the link when result is Ok, else nullptr and why.
struct RobotiqModbusLinkOpened {
  DeviceResult result;
  std::unique_ptr<RobotiqModbusLink> link;
};

class RobotiqModbusLink final : public RobotiqLink {
 public:
  // `device`: the serial device ("/dev/ttyUSB0"); NotConnected naming it when it cannot be
  // opened or configured.
  static RobotiqModbusLinkOpened open(const std::string& device,
                                      RobotiqModbusLinkOptions options = {});
  RobotiqModbusLink(const RobotiqModbusLink&) = delete;
  RobotiqModbusLink& operator=(const RobotiqModbusLink&) = delete;
  RobotiqModbusLink(RobotiqModbusLink&&) = delete;
  RobotiqModbusLink& operator=(RobotiqModbusLink&&) = delete;
  ~RobotiqModbusLink() override;  // closes the line

  DeviceResult write(const RobotiqActionRequest& request) override;
  DeviceResult read(RobotiqStatus& status) override;
  std::string describe() const override;  // "Modbus RTU /dev/ttyUSB0"

 private:
  RobotiqModbusLink(std::string device, _modbus* context);
  // The failed call's errno as a status (Timeout, Fault for a Modbus exception or a bad frame,
  // ConnectionLost otherwise), the line flushed so a late reply is not taken for the next one.
  DeviceResult failure(const std::string& what);

  const std::string device_;
  std::mutex mutex_;
  _modbus* context_;  // owned
};

}  // namespace busboy
