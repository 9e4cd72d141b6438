// The Robotiq 2F-85's status values, the same numbers over the URCap socket (STA, OBJ, FLT) and
// over Modbus (gSTA, gOBJ, gFLT): digest 6.1 and 6.2, ur_rtde robotiq_gripper.h (eFaultCode).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "devices/devices.h"

namespace busboy {

// STA / gSTA.
enum class RobotiqActivation : std::uint8_t {
  Reset = 0,       // not activated (or being reset)
  Activating = 1,  // activation under way
  Unused = 2,      // not used by the 2F-85
  Active = 3,      // activation done: takes motion requests
};
std::string_view toString(RobotiqActivation activation);

// FLT / gFLT, the codes ur_rtde names; the manual reserves the others (1-4, 6).
enum class RobotiqFault : std::uint8_t {
  None = 0x00,
  ActionDelayed = 0x05,        // a motion asked for before the activation finished
  ActivationBitNotSet = 0x07,  // a motion asked for without rACT
  OverTemperature = 0x08,
  NoCommunication = 0x09,  // no request for at least 1 s
  UnderVoltage = 0x0A,
  AutoReleaseInProgress = 0x0B,  // automatic release running
  InternalFault = 0x0C,
  ActivationFault = 0x0D,  // activation could not finish
  OverCurrent = 0x0E,
  AutoReleaseCompleted = 0x0F,
};

// "0x08 over-temperature"; an unnamed code reads "0x03 reserved fault code".
std::string describeRobotiqFault(std::uint8_t code);
// Whether a gFLT code stops the gripper until a reset. 0x05 and 0x07 only refuse one request
// and clear with the next valid one.
bool robotiqFaultBlocksMotion(std::uint8_t code);

// OBJ / gOBJ, 0..3; a code above 3 is std::invalid_argument (only two bits carry it).
GripperObjectStatus objectStatusFromCode(std::uint8_t code);
std::uint8_t objectStatusCode(GripperObjectStatus status);

// The gripper status: the Modbus status registers 0x07D0..0x07D2 (robotiq_modbus.h), or the
// same values read one by one over the socket (STA, OBJ, FLT, PRE, POS).
struct RobotiqStatus {
  bool activated = false;                                    // gACT: echo of rACT
  bool go_to = false;                                        // gGTO: echo of rGTO
  RobotiqActivation activation = RobotiqActivation::Reset;   // gSTA
  GripperObjectStatus object = GripperObjectStatus::Moving;  // gOBJ
  std::uint8_t fault = 0;  // gFLT, RobotiqFault's codes (kFLT, the nibble above, dropped)
  std::uint8_t requested_position = 0;                   // gPR: echo of rPR
  std::uint8_t position = 0;                             // gPO: 0 open .. 255 closed
  std::uint8_t current = 0;                              // gCU: about 10 mA per count
  double currentAmps() const { return current * 0.01; }  // A
  bool operator==(const RobotiqStatus&) const = default;
};

}  // namespace busboy
