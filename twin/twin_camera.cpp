#include "twin_camera.h"

#include "common/check.h"

namespace busboy {

void TwinCamera::setTruth(const TableState& truth) { scene_.setTable(truth); }

DeviceResult TwinCamera::capture(RgbdFrame& frame, std::chrono::milliseconds timeout) {
  {
    const std::lock_guard lock(mutex_);
    if (fault_ == DeviceStatus::Timeout) {
      return DeviceResult::failed(fault_,
                                  "no frame within " + std::to_string(timeout.count()) + " ms");
    }
    if (fault_ != DeviceStatus::Ok)
      return DeviceResult::failed(fault_, "the camera is in " + std::string(toString(fault_)));
  }
  try {
    frame = camera_.capture(scene_, rng_);
  } catch (const std::exception& e) {
    return DeviceResult::failed(DeviceStatus::Fault, e.what());
  }
  const std::lock_guard lock(mutex_);
  if (corrupt_frames_ > 0) {
    --corrupt_frames_;
    frame.depth_mm.resize(frame.depth_mm.size() / 2);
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

void TwinCamera::corruptNextFrames(int frames) {
  BUSBOY_CHECK(frames >= 0, "TwinCamera::corruptNextFrames: the count must not be negative, got " +
                                std::to_string(frames));
  const std::lock_guard lock(mutex_);
  corrupt_frames_ = frames;
}

}  // namespace busboy
