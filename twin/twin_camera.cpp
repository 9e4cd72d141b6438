#include "twin_camera.h"

namespace busboy {

void TwinCamera::setTruth(const TableState& truth) { scene_.setTable(truth); }

DeviceResult TwinCamera::capture(RgbdFrame& frame, std::chrono::milliseconds timeout) {
  {
    const std::lock_guard lock(mutex_);
    if (fault_ == DeviceStatus::Timeout) {
      return DeviceResult::failed(fault_, "no frame within " + std::to_string(timeout.count()) + " ms");
    }
    if (fault_ != DeviceStatus::Ok) return DeviceResult::failed(fault_, "the camera is in " + std::string(toString(fault_)));
  }
  try {
    frame = camera_.capture(scene_, rng_);
  } catch (const std::exception& e) {
    return DeviceResult::failed(DeviceStatus::Fault, e.what());
  }
  return DeviceResult::ok();
}

DeviceStatus TwinCamera::status() const {
  const std::lock_guard lock(mutex_);
  return fault_;
}

DeviceResult TwinCamera::resetFault() {
  const std::lock_guard lock(mutex_);
  fault_ = DeviceStatus::Ok;
  return DeviceResult::ok();
}

void TwinCamera::injectFault(DeviceStatus status) {
  const std::lock_guard lock(mutex_);
  fault_ = status;
}

}  // namespace busboy
