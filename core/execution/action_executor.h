// Executes one planned action on the devices: expands it into the cell's motion (the same
// sequence the time model times), checks every target against the joint limits and the cell's
// workspace before sending it, and stops at the first device fault.
#pragma once

#include <string>

#include "devices/devices.h"
#include "kinematics/cell_motion.h"
#include "model/table_state.h"
#include "planning/action.h"

namespace busboy {

// Where the tool centre point may go, table frame: the table and the bin with a margin, from
// just above the table top to below the camera.
struct Workspace {
  double x_min = -0.50;
  double x_max = 0.80;
  double y_min = -0.45;
  double y_max = 0.40;
  double z_min = 0.0;
  double z_max = 0.70;
  bool contains(const Eigen::Vector3d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max && p.z() >= z_min && p.z() <= z_max;
  }
};

struct ExecutionReport {
  bool completed = false;
  int steps = 0;           // steps in the action's motion
  int steps_sent = 0;      // commands the devices accepted
  int bin_trips = 0;
  std::string failure;     // what stopped it, when not completed
  DeviceStatus status = DeviceStatus::Ok;
};

class ActionExecutor {
 public:
  // checkpoint_spacing: how densely straight moves are checked for reachability (m); use the same
  // as whatever the action's time or feasibility was judged with.
  ActionExecutor(const CellMotion& motion, Arm& arm, Gripper& gripper, Workspace workspace = {},
                 double gripper_force = 60.0, double checkpoint_spacing = 0.005);
  ActionExecutor(const ActionExecutor&) = delete;
  ActionExecutor& operator=(const ActionExecutor&) = delete;
  ActionExecutor(ActionExecutor&&) = delete;
  ActionExecutor& operator=(ActionExecutor&&) = delete;
  ~ActionExecutor() = default;

  // `planned_in` is the state the action was planned in (it sets the grasp widths).
  ExecutionReport execute(const Action& action, const TableState& planned_in);

 private:
  const CellMotion& motion_;
  Arm& arm_;
  Gripper& gripper_;
  Workspace workspace_;
  double force_;
  double spacing_;
};

}  // namespace busboy
