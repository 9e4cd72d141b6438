#include "perceiving_observer.h"

#include "perception/detection_score.h"
#include "planning/nominal_outcome.h"

namespace busboy {
namespace {

// The action with every item id it names passed through `rename`; nullopt if one has no name.
template <typename Rename>
std::optional<Action> renamed(const Action& action, Rename&& rename) {
  bool ok = true;
  const auto one = [&](std::string& id) {
    const std::optional<std::string> to = rename(id);
    if (to) {
      id = *to;
    } else {
      ok = false;
    }
  };
  const auto grasp = [&](Grasp& g) {
    for (std::string& id : g.targets) one(id);
  };
  const auto pull = [&](Pull& p) {
    one(p.moved);
    one(p.toward);
  };
  const auto stack = [&](StackMove& s) {
    one(s.moved);
    one(s.onto);
  };
  Action out = action;
  std::visit(
      [&](auto& a) {
        using T = std::decay_t<decltype(a)>;
        if constexpr (std::is_same_v<T, Grasp>) grasp(a);
        if constexpr (std::is_same_v<T, Pull>) pull(a);
        if constexpr (std::is_same_v<T, StackMove>) stack(a);
        if constexpr (std::is_same_v<T, PullGrasp>) {
          pull(a.pull);
          grasp(a.grasp);
        }
        if constexpr (std::is_same_v<T, StackGrasp>) {
          stack(a.stack);
          grasp(a.grasp);
        }
      },
      out);
  return ok ? std::optional<Action>(std::move(out)) : std::nullopt;
}

}  // namespace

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
  std::optional<Action> out = renamed(decided, [&](const std::string& id) -> std::optional<std::string> {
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

}  // namespace busboy
