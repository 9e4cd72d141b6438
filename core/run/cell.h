// The cell a clearing run works in: the arm, gripper and camera behind the device interfaces,
// how the table is seen, and how an action is carried out. The simulated cell (sim/
// simulated_cell.h) and the real cell are two Cells; the run (run/clearing_run.h) never knows
// which it has.
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include "devices/devices.h"
#include "execution/action_executor.h"
#include "execution/execution_control.h"
#include "model/camera_frame.h"
#include "perception/item_detector.h"
#include "perception/tracker.h"
#include "run/run_metrics.h"

namespace busboy {

// One look at the table: the state the policy decides from, and, where a camera gave it, the
// frame with what was detected and tracked in it.
struct Sighting {
  TableState table;
  std::shared_ptr<const RgbdFrame> frame;
  std::shared_ptr<const Detection> detection;
  std::shared_ptr<const TrackResult> tracked;
};

struct Perception {
  std::optional<Sighting> sighting;
  std::optional<DeviceFault> fault;  // when there is no sighting: which device failed
};

struct CellActionResult {
  ExecutionResult execution;  // how the devices did
  double seconds = 0.0;       // what the action took, sensing and planning included
  ActionEffects effects;
};

class Cell {
 public:
  Cell() = default;
  Cell(const Cell&) = delete;
  Cell& operator=(const Cell&) = delete;
  Cell(Cell&&) = delete;
  Cell& operator=(Cell&&) = delete;
  virtual ~Cell() = default;

  virtual std::string_view name() const = 0;
  // The devices, for their state and for recovery; null where the cell has no such device (a
  // cell whose actions a time model plays has no arm or gripper; one that sees the truth no
  // camera). Safe to read from any thread (devices/devices.h).
  virtual Arm* arm() = 0;
  virtual Gripper* gripper() = 0;
  virtual Camera* camera() = 0;

  // Looks at the table.
  virtual Perception perceive() = 0;
  // Carries out `decided`, planned in `observed`, under `control`; `on_step` after every motion
  // step, `on_hold` when the action starts and ends waiting out a pause.
  virtual CellActionResult execute(const Action& decided, const TableState& observed,
                                   ExecutionControl& control, const StepCallback& on_step,
                                   const HoldCallback& on_hold) = 0;
  // Items on the table as the cell knows them now.
  virtual int itemsOnTable() const = 0;
};

}  // namespace busboy
