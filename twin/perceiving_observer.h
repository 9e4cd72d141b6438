// The closed loop of the twin: the policy sees what the camera sees. Each observation renders the
// true table with the simulated D455, detects the items in the frame (perception/item_detector.h)
// and keeps their ids by tracking them against what the last action was planned to leave
// (perception/tracker.h): exactly what the real cell does, with the simulator's truth used only
// to play the world, never shown to the policy.
//
// The world needs to know which true item a decision names: each perceived item is the true item
// it was matched to in the frame (nearest of its kind, within a gate; a stand-in for the gripper
// meeting whatever is at that place). A decision naming a perceived item with no true item behind
// it (a phantom) grasps nothing.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "camera_rig.h"
#include "perception/item_detector.h"
#include "perception/tracker.h"
#include "sim/episode.h"

namespace busboy {

struct PerceptionCounts {
  int frames = 0;
  int unexplained = 0;  // blobs reported as no known kind
  int appeared = 0;     // items the tracker had not expected
  int vanished = 0;     // expected items not seen
  int phantoms = 0;     // decisions naming an item that was not there
};

class PerceivingObserver final : public StateObserver {
 public:
  // rig: the camera of this thread, which must outlive the observer.
  explicit PerceivingObserver(CameraRig& rig, const CellParameters& cell = defaultCell(),
                              const DetectorParameters& detector = {}, const TrackerParameters& tracker = {});

  TableState observe(const TableState& truth, Rng& rng) override;
  std::optional<Action> ground(const Action& decided, const TableState& truth) override;
  void acted(const Action& decided, const TableState& observed) override;

  const PerceptionCounts& counts() const { return counts_; }

 private:
  CameraRig& rig_;
  CellParameters cell_;
  DetectorParameters detector_;
  TrackerParameters tracker_;
  std::optional<TableState> expected_;          // the last observation with the last action applied
  std::map<std::string, std::string> to_truth_;  // perceived id -> true id, from the last frame
  PerceptionCounts counts_;
};

// Makes a perceiving observer per episode for batch evaluation (EvaluationSettings::observers),
// each looking through the camera of its thread, which is made on the thread's first episode
// (each holds a GL context) and kept for the thread's life.
std::function<std::unique_ptr<StateObserver>()> perceivingObservers(const CameraRigOptions& rig = {});

}  // namespace busboy
