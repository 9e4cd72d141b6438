#include "robotiq/robotiq_status.h"

#include <cstdio>
#include <stdexcept>

namespace busboy {

std::string_view toString(RobotiqActivation activation) {
  switch (activation) {
    case RobotiqActivation::Reset: return "reset";
    case RobotiqActivation::Activating: return "activating";
    case RobotiqActivation::Unused: return "unused";
    case RobotiqActivation::Active: return "active";
  }
  return "?";
}

bool robotiqFaultBlocksMotion(std::uint8_t code) {
  return code != 0 && code != static_cast<std::uint8_t>(RobotiqFault::ActionDelayed) &&
         code != static_cast<std::uint8_t>(RobotiqFault::ActivationBitNotSet);
}

std::string describeRobotiqFault(std::uint8_t code) {
  const char* text = "reserved fault code";
  switch (static_cast<RobotiqFault>(code)) {
    case RobotiqFault::None: text = "no fault"; break;
    case RobotiqFault::ActionDelayed: text = "action delayed, activation not complete"; break;
    case RobotiqFault::ActivationBitNotSet: text = "activation bit not set"; break;
    case RobotiqFault::OverTemperature: text = "over-temperature"; break;
    case RobotiqFault::NoCommunication: text = "no communication for at least 1 s"; break;
    case RobotiqFault::UnderVoltage: text = "under-voltage"; break;
    case RobotiqFault::AutoReleaseInProgress: text = "automatic release in progress"; break;
    case RobotiqFault::InternalFault: text = "internal fault"; break;
    case RobotiqFault::ActivationFault: text = "activation fault"; break;
    case RobotiqFault::OverCurrent: text = "over-current"; break;
    case RobotiqFault::AutoReleaseCompleted: text = "automatic release completed"; break;
  }
  char head[8];
  std::snprintf(head, sizeof head, "0x%02X ", code);
  return head + std::string(text);
}

GripperObjectStatus objectStatusFromCode(std::uint8_t code) {
  switch (code) {
    case 0: return GripperObjectStatus::Moving;
    case 1: return GripperObjectStatus::StoppedOpening;
    case 2: return GripperObjectStatus::StoppedClosing;
    case 3: return GripperObjectStatus::AtPosition;
    default: break;
  }
  throw std::invalid_argument("Robotiq object status " + std::to_string(code) + " is not 0..3");
}

std::uint8_t objectStatusCode(GripperObjectStatus status) {
  switch (status) {
    case GripperObjectStatus::Moving: return 0;
    case GripperObjectStatus::StoppedOpening: return 1;
    case GripperObjectStatus::StoppedClosing: return 2;
    case GripperObjectStatus::AtPosition: return 3;
  }
  return 0;
}

}  // namespace busboy
