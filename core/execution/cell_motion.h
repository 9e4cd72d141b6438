// How the cell's arm executes each planned primitive: the motion sequence of URScript moves and
// gripper strokes a primitive expands into, with its duration. This is the kinematic ground
// truth for time: the time model, the executor and the twin's animation all use it. It is also
// the one source of the execution parameters (limits, gripper speed and force, the IK checkpoint
// spacing along straight moves, the workspace), so that what the planner judged feasible is what
// the executor checks and the devices do.
//
// Every action starts and ends at the home pose above the bin, where the arm is out of the
// camera's view and a trip to the bin ends anyway. Heights are of the tool centre point in the
// table frame, metres.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "common/result.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/moves.h"
#include "kinematics/robot_model.h"
#include "model/cell_parameters.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"
#include "planning/planning_model.h"

namespace busboy {

struct GripperTiming {
  double stroke = 0.085;   // 2F-85 full opening, m
  double speed = 0.15;     // finger speed, m/s (the 2F-85 moves at 0.02-0.15 m/s)
  double settle_s = 0.10;  // the fingers' force settling after contact, s
  double force = 60.0;     // grasping force, N (the 2F-85 gives 20-235 N)
};

// Where the tool centre point may go, table frame: the table and the bin with a margin, from
// the table top to below the camera. Derived from the cell (workspaceOf).
struct Workspace {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
  bool contains(const Eigen::Vector3d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max && p.z() >= z_min &&
           p.z() <= z_max;
  }
};
// The table and the bin's opening grown by `margin` (m) sideways; z from the table top to
// `margin` below the camera.
Workspace workspaceOf(const CellParameters& cell, double margin = 0.10);

// Metres between inverse-kinematics checks along straight moves: dense enough that no
// unreachable stretch hides between two checks on this cell, sparse enough for the planner.
inline constexpr double kCheckpointSpacing = 0.05;

struct MotionClearances {
  // Above a grasp, pull or place point before descending and after lifting; from there a movej
  // carries to the bin (every point of the table is reachable top-down up to about 0.2 m).
  double approach_height = 0.10;
  double bin_drop_height = 0.35;  // tool height above the bin where it releases (the home pose)
};

struct GripperStroke {
  double from_width = 0.0;
  double to_width = 0.0;
  double duration = 0.0;
  // Set while the arm travels to the next point (the fingers finish first): costs no time.
  bool during_travel = false;
  // The close of a grasp: the fingers must end on an object (else the grasp came up empty).
  bool grasps = false;
};

struct MotionStep {
  std::string label;  // "approach", "descend", "close", "lift", "to bin", "release", ...
  std::variant<JointMove, LinearMove, GripperStroke> motion;
  double duration = 0.0;
  JointVector end{};  // joints at the end of the step
};

struct MotionPlan {
  std::vector<MotionStep> steps;
  double duration = 0.0;  // sum of the steps, seconds
  int bin_trips = 0;
};

// A motion's time alone, what a time model needs.
struct MotionTiming {
  double duration = 0.0;  // seconds
  int bin_trips = 0;
};

class MoveMemo;

class CellMotion {
 public:
  CellMotion(RobotModel robot, const CellParameters& cell, MotionLimits limits = {},
             GripperTiming gripper = {}, MotionClearances clearances = {},
             double checkpoint_spacing = kCheckpointSpacing);
  CellMotion(const CellMotion&) = default;
  CellMotion& operator=(const CellMotion&) = delete;
  CellMotion(CellMotion&&) = default;
  CellMotion& operator=(CellMotion&&) = delete;
  ~CellMotion() = default;

  // The motion of `action` from `before` (the state it was planned in), starting at home;
  // refused, naming the step and the point, when the arm cannot reach some part of it.
  Result<MotionPlan> expand(const Action& action, const TableState& before) const;
  // The duration of expand's plan, to the bit, or its refusal, without the trajectories. The
  // moves are remembered by their start and target, shared by the copies of this object, and
  // one planned before is not planned again: the planner times thousands of actions that share
  // their first moves. Thread-safe.
  Result<MotionTiming> time(const Action& action, const TableState& before) const;

  const RobotModel& robot() const { return robot_; }
  const JointVector& home() const { return home_; }
  // The configuration every target is reached in: the home pose's (elbow up).
  const IkBranch& branch() const { return branch_; }
  const Eigen::Isometry3d& binDropPose() const { return bin_drop_; }
  const MotionLimits& limits() const { return limits_; }
  const GripperTiming& gripper() const { return gripper_; }
  const MotionClearances& clearances() const { return clearances_; }
  double checkpointSpacing() const { return spacing_; }
  const Workspace& workspace() const { return workspace_; }
  double gripperSeconds(double from_width, double to_width) const;
  // The least expand's plan of an action of `kind` can take, wherever on the table it is,
  // seconds: its straight moves of known length (every descend, lift, place and retreat spans
  // at least approach_height) at the linear limits, every finger stroke's settling and the part
  // of the stroke no closed width can spare, and its two joint moves from and back to home at
  // homeLegSeconds each. Its other joint moves and its drags are bounded by zero. A planner
  // prunes with it before it plans an action.
  double leastDuration(ActionKind kind) const;
  // The least a joint move takes between home and a pose whose tool centre point is above the
  // table grown by kTableReachMargin: the tool travels at least the bin drop point's distance
  // from there, and a joint that turns by dq moves it by at most r dq, r the link lengths after
  // the joint and the tool offset added up; so the leading joint turns by at least that
  // distance over the sum of the six r. Seconds; 0 when the bin is over the table.
  double homeLegSeconds() const { return home_leg_s_; }
  static constexpr double kTableReachMargin = 0.10;  // m, for items whose rim overhangs

 private:
  RobotModel robot_;
  PlanningModel planning_;
  MotionLimits limits_;
  GripperTiming gripper_;
  MotionClearances clearances_;
  double spacing_;
  Workspace workspace_;
  Eigen::Isometry3d bin_drop_;
  JointVector home_{};
  IkBranch branch_{};
  double home_leg_s_ = 0.0;
  std::shared_ptr<MoveMemo> memo_;

  Result<MotionPlan> sequence(const Action& action, const TableState& before, MoveMemo* memo) const;
};

}  // namespace busboy
