#include "devices/devices.h"

namespace busboy {

std::string_view toString(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Ok: return "ok";
    case DeviceStatus::NotConnected: return "not connected";
    case DeviceStatus::NotReady: return "not ready";
    case DeviceStatus::Busy: return "busy";
    case DeviceStatus::InvalidCommand: return "invalid command";
    case DeviceStatus::ProtectiveStop: return "protective stop";
    case DeviceStatus::Fault: return "fault";
  }
  return "unknown";
}

}  // namespace busboy
