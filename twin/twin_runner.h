// One episode's simulated cell hardware: a clock, the simulated arm (starting at home) and
// gripper, and the executor driving them; runs actions as the real cell would.
#pragma once

#include <memory>

#include "execution/action_executor.h"
#include "sim/device_runner.h"
#include "simulated_devices.h"

namespace busboy {

class TwinRunner final : public ActionRunner {
 public:
  TwinRunner(std::shared_ptr<const CellMotion> motion, const KinematicTimeModel::Parameters& overheads,
             double real_time_factor = 0.0);
  double run(const Action& action, const TableState& planned_in) override { return runner_.run(action, planned_in); }

  SimulatedArm& arm() { return arm_; }
  SimulatedGripper& gripper() { return gripper_; }
  double now() const { return clock_->now(); }

 private:
  std::shared_ptr<const CellMotion> motion_;
  std::shared_ptr<SimulatedClock> clock_;
  SimulatedArm arm_;
  SimulatedGripper gripper_;
  ActionExecutor executor_;
  DeviceRunner runner_;
};

}  // namespace busboy
