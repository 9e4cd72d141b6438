// How a cell with a camera sees its table: capture a frame (with a timeout), detect the
// tableware in it (perception/item_detector.h) and keep the items' ids by tracking them against
// what the last action was planned to leave (perception/tracker.h). The same loop serves the
// twin's camera and the real D455.
#pragma once

#include <chrono>
#include <optional>

#include "devices/devices.h"
#include "perception/item_detector.h"
#include "perception/tracker.h"
#include "planning/action.h"
#include "run/cell.h"

namespace busboy {

struct PerceiverSettings {
  CellParameters cell = defaultCell();
  DetectorParameters detector{};
  TrackerParameters tracker{};
  std::chrono::milliseconds capture_timeout{2000};
};

struct PerceptionCounts {
  int frames = 0;
  int unexplained = 0;  // blobs reported as no known kind
  int appeared = 0;     // items the tracker had not expected
  int vanished = 0;     // expected items not seen
};

class TablePerceiver {
 public:
  // The camera must outlive the perceiver.
  explicit TablePerceiver(Camera& camera, PerceiverSettings settings = {});
  TablePerceiver(const TablePerceiver&) = delete;
  TablePerceiver& operator=(const TablePerceiver&) = delete;
  TablePerceiver(TablePerceiver&&) = delete;
  TablePerceiver& operator=(TablePerceiver&&) = delete;
  ~TablePerceiver() = default;

  // A camera that fails or times out, or a frame that is no view of the table, is a fault of the
  // camera with its message.
  Perception perceive();
  // After every action: the next frame is tracked against `observed` with `decided` applied.
  void acted(const Action& decided, const TableState& observed);

  const PerceptionCounts& counts() const { return counts_; }
  Camera& camera() { return camera_; }

 private:
  Camera& camera_;
  PerceiverSettings settings_;
  std::optional<TableState> expected_;
  PerceptionCounts counts_;
};

}  // namespace busboy
