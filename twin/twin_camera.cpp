#include "twin_camera.h"

namespace busboy {

void TwinCamera::setTruth(const TableState& truth) {
  truth_ = truth;
  scene_.setTable(truth);
}

DeviceResult TwinCamera::capture(RgbdFrame& frame) {
  try {
    frame = camera_.capture(scene_, rng_, truth_ ? &*truth_ : nullptr);
  } catch (const std::exception& e) {
    return DeviceResult::failed(DeviceStatus::Fault, e.what());
  }
  return DeviceResult::ok();
}

}  // namespace busboy
