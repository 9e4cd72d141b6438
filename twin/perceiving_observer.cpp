#include "perceiving_observer.h"

#include "perception/detection_score.h"
#include "planning/nominal_outcome.h"

namespace busboy {

PerceivingObserver::PerceivingObserver(CameraRig& rig, const CellParameters& cell, const DetectorParameters& detector,
                                       const TrackerParameters& tracker)
    : rig_(rig), cell_(cell), detector_(detector), tracker_(tracker) {}

TableState PerceivingObserver::observe(const TableState& truth, Rng& rng) {
  const RgbdFrame frame = rig_.shoot(truth, rng);
  const Detection detection = detectItems(frame, cell_, detector_);
  const TrackResult tracked = trackItems(expected_ ? *expected_ : TableState(cell_.table), detection.state, tracker_);
  ++counts_.frames;
  counts_.unexplained += static_cast<int>(detection.unexplained.size());
  counts_.appeared += expected_ ? static_cast<int>(tracked.appeared.size()) : 0;
  counts_.vanished += static_cast<int>(tracked.vanished.size());
  to_truth_.clear();
  for (const ItemMatch& m : matchItems(truth, tracked.state)) to_truth_[m.detected_id] = m.true_id;
  return tracked.state;
}

std::optional<Action> PerceivingObserver::ground(const Action& decided, const TableState& /*truth*/) {
  std::optional<Action> out = withItemIds(decided, [&](const std::string& id) -> std::optional<std::string> {
    const auto it = to_truth_.find(id);
    if (it == to_truth_.end()) return std::nullopt;
    return it->second;
  });
  if (!out) ++counts_.phantoms;
  return out;
}

void PerceivingObserver::acted(const Action& decided, const TableState& observed) {
  expected_ = applyNominal(observed, decided);
}

std::function<std::unique_ptr<StateObserver>()> perceivingObservers(const CameraRigOptions& rig) {
  return [rig]() -> std::unique_ptr<StateObserver> {
    thread_local std::unique_ptr<CameraRig> camera;
    if (!camera) camera = std::make_unique<CameraRig>(rig);
    return std::make_unique<PerceivingObserver>(*camera);
  };
}

}  // namespace busboy
