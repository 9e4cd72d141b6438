// Runs actions on devices: the executor sends the action's motion to the arm and the gripper,
// the action's time is what the devices' clock says it took, plus the same per-action overheads
// and bin delays the kinematic time model adds.
#pragma once

#include <functional>

#include "execution/action_executor.h"
#include "sim/episode.h"
#include "sim/kinematic_time_model.h"

namespace busboy {

class DeviceRunner final : public ActionRunner {
 public:
  // clock: the devices' time in seconds (simulated or real).
  DeviceRunner(ActionExecutor& executor, std::function<double()> clock, const KinematicTimeModel::Parameters& overheads);
  // Throws std::runtime_error with the executor's report when the devices could not finish.
  double run(const Action& action, const TableState& planned_in) override;

 private:
  ActionExecutor& executor_;
  std::function<double()> clock_;
  KinematicTimeModel::Parameters overheads_;
};

}  // namespace busboy
