#include "devices/devices.h"

namespace busboy {

std::string_view toString(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Ok: return "ok";
    case DeviceStatus::NotConnected: return "not connected";
    case DeviceStatus::NotReady: return "not ready";
    case DeviceStatus::Busy: return "busy";
    case DeviceStatus::InvalidCommand: return "invalid command";
    case DeviceStatus::Cancelled: return "cancelled";
    case DeviceStatus::Timeout: return "timed out";
    case DeviceStatus::ConnectionLost: return "connection lost";
    case DeviceStatus::ProtectiveStop: return "protective stop";
    case DeviceStatus::EmergencyStop: return "emergency stop";
    case DeviceStatus::Fault: return "fault";
  }
  return "unknown";
}

bool isFault(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Timeout:
    case DeviceStatus::ConnectionLost:
    case DeviceStatus::ProtectiveStop:
    case DeviceStatus::EmergencyStop:
    case DeviceStatus::Fault:
    case DeviceStatus::NotConnected:
    case DeviceStatus::NotReady: return true;
    case DeviceStatus::Ok:
    case DeviceStatus::Busy:
    case DeviceStatus::InvalidCommand:
    case DeviceStatus::Cancelled: return false;
  }
  return true;
}

std::string DeviceFault::describe() const {
  return device + ": " + std::string(toString(status)) + (message.empty() ? "" : ": " + message);
}

std::string_view toString(RobotMode mode) {
  switch (mode) {
    case RobotMode::Disconnected: return "disconnected";
    case RobotMode::Booting: return "booting";
    case RobotMode::PowerOff: return "power off";
    case RobotMode::Idle: return "idle";
    case RobotMode::Running: return "running";
  }
  return "unknown";
}

std::string_view toString(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Normal: return "normal";
    case SafetyMode::Reduced: return "reduced";
    case SafetyMode::ProtectiveStop: return "protective stop";
    case SafetyMode::SafeguardStop: return "safeguard stop";
    case SafetyMode::EmergencyStop: return "emergency stop";
    case SafetyMode::Fault: return "fault";
  }
  return "unknown";
}

std::string_view toString(GripperObjectStatus status) {
  switch (status) {
    case GripperObjectStatus::Moving: return "moving";
    case GripperObjectStatus::StoppedOpening: return "stopped on an object while opening";
    case GripperObjectStatus::StoppedClosing: return "holding an object";
    case GripperObjectStatus::AtPosition: return "at the requested position";
  }
  return "unknown";
}

}  // namespace busboy
