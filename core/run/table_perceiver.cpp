#include "run/table_perceiver.h"

#include "planning/nominal_outcome.h"

namespace busboy {

TablePerceiver::TablePerceiver(Camera& camera, PerceiverSettings settings)
    : camera_(camera), settings_(std::move(settings)) {}

Perception TablePerceiver::perceive() {
  auto frame = std::make_shared<RgbdFrame>();
  if (const DeviceResult r = camera_.capture(*frame, settings_.capture_timeout); !r) {
    return Perception{std::nullopt, DeviceFault{"camera", r.status, r.message}};
  }
  std::shared_ptr<Detection> detection;
  try {
    detection =
        std::make_shared<Detection>(detectItems(*frame, settings_.cell, settings_.detector));
  } catch (const FrameError& e) {
    return Perception{std::nullopt, DeviceFault{"camera", DeviceStatus::Fault,
                                                std::string("bad frame: ") + e.what()}};
  }
  auto tracked = std::make_shared<TrackResult>(
      trackItems(expected_ ? *expected_ : TableState(settings_.cell.table), detection->state,
                 settings_.tracker));
  ++counts_.frames;
  counts_.unexplained += static_cast<int>(detection->unexplained.size());
  counts_.appeared += expected_ ? static_cast<int>(tracked->appeared.size()) : 0;
  counts_.vanished += static_cast<int>(tracked->vanished.size());
  Sighting sighting{tracked->state, std::move(frame), std::move(detection), tracked};
  return Perception{std::move(sighting), std::nullopt};
}

void TablePerceiver::acted(const Action& decided, const TableState& observed) {
  expected_ = applyNominal(observed, decided);
}

}  // namespace busboy
