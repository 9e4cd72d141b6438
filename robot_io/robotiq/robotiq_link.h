// The transport between the Robotiq driver (robotiq_gripper.h) and a 2F-85: the URCap socket on
// the robot (robotiq_socket_link.h) or Modbus RTU on a serial line (robotiq_modbus_link.h). The
// driver only writes the three action request values and reads the status, so both transports
// look the same to it. Positions, speeds and forces are device counts 0..255 (no units here).
//
// IO faults come back as DeviceResult statuses, never as exceptions: NotConnected (cannot reach
// the gripper), Timeout (no answer in the link's time), ConnectionLost (the link broke), Fault
// (an answer that cannot be the gripper's; the message quotes it).
//
// Threading: every implementation serializes its calls, so write() and read() are safe from
// several threads (a move polling on one, state() or stop() on another).
#pragma once

#include <string>

#include "devices/devices.h"
#include "robotiq/robotiq_modbus.h"
#include "robotiq/robotiq_status.h"

namespace busboy {

class RobotiqLink {
 public:
  RobotiqLink() = default;
  RobotiqLink(const RobotiqLink&) = delete;
  RobotiqLink& operator=(const RobotiqLink&) = delete;
  RobotiqLink(RobotiqLink&&) = delete;
  RobotiqLink& operator=(RobotiqLink&&) = delete;
  virtual ~RobotiqLink() = default;

  // Sends the whole action request (rACT, rGTO, rATR, rARD, rPR, rSP, rFR) and waits until the
  // gripper accepted it.
  virtual DeviceResult write(const RobotiqActionRequest& request) = 0;
  // Reads the status; `status` is written only when the result is Ok.
  virtual DeviceResult read(RobotiqStatus& status) = 0;
  // "socket 127.0.0.1:63352", "Modbus RTU /dev/ttyUSB0": names the gripper in messages.
  virtual std::string describe() const = 0;
};

}  // namespace busboy
