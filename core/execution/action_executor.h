// Executes one planned action on the devices: expands it into the cell's motion (the same
// sequence the time model times), checks every target against the joint limits and the cell's
// workspace before anything moves, sends the steps one by one under the operator's control
// (pause, abort), checks after every grasp that the fingers hold something, and stops arm and
// gripper at the first device fault. Reports how it ended like MoveIt's execution status.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "devices/devices.h"
#include "execution/cell_motion.h"
#include "execution/execution_control.h"
#include "model/table_state.h"
#include "planning/action.h"

namespace busboy {

enum class ExecutionStatus {
  Succeeded,  // every step done
  Cancelled,  // aborted by the operator
  TimedOut,   // a device did not answer in time
  Aborted,    // a device stopped it: protective or emergency stop, lost connection, fault
  Failed,     // refused before moving (unreachable, outside the workspace) or an empty grasp
};
std::string_view toString(ExecutionStatus status);

struct ExecutionResult {
  ExecutionStatus status = ExecutionStatus::Succeeded;
  int steps = 0;       // steps in the action's motion
  int steps_done = 0;  // steps the devices completed
  int bin_trips = 0;   // trips to the bin completed
  // The step it stopped at (index into the motion, and its label), when it did not succeed.
  std::optional<int> stopped_at;
  std::string step;
  std::optional<DeviceFault> fault;  // the device whose fault stopped it
  bool empty_grasp = false;          // the fingers closed on nothing
  std::string message;               // what happened, for the log, when it did not succeed

  bool succeeded() const { return status == ExecutionStatus::Succeeded; }
};

struct StepProgress {
  int index = 0;  // of the step just completed
  int count = 0;
  const MotionStep* step = nullptr;
};
using StepCallback = std::function<void(const StepProgress&)>;
// Told true when the executor starts waiting out a pause, false when it goes on.
using HoldCallback = std::function<void(bool held)>;

class ActionExecutor {
 public:
  // The motion and the devices must outlive the executor.
  ActionExecutor(const CellMotion& motion, Arm& arm, Gripper& gripper);
  ActionExecutor(const ActionExecutor&) = delete;
  ActionExecutor& operator=(const ActionExecutor&) = delete;
  ActionExecutor(ActionExecutor&&) = delete;
  ActionExecutor& operator=(ActionExecutor&&) = delete;
  ~ActionExecutor() = default;

  // `planned_in` is the state the action was planned in (it sets the grasp widths). Without a
  // control the action cannot be paused or aborted.
  ExecutionResult execute(const Action& action, const TableState& planned_in,
                          ExecutionControl* control = nullptr, const StepCallback& on_step = {},
                          const HoldCallback& on_hold = {});

 private:
  DeviceResult send(const MotionStep& step, std::stop_token stop);
  // After an empty grasp: open the fingers and go back up to where the descent began.
  void retreat(const MotionPlan& plan, int close_index);

  const CellMotion& motion_;
  Arm& arm_;
  Gripper& gripper_;
};

}  // namespace busboy
