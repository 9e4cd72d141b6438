// Closed-form inverse kinematics of a UR arm (the six-axis geometry with three parallel middle
// joints): joint 1 from the wrist centre's offset d4, joint 5 and 6 from the tool's orientation,
// joints 2 and 3 as a planar two-link arm, joint 4 from what remains.
// Every returned solution reproduces the requested tool pose and lies within the joint limits;
// solutions found at the edge of acos's domain or at the wrist singularity, where rounding can
// matter, are checked by forward kinematics. Where two branches give the same joints (at a
// singularity) the solution is kept once, under the first branch.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kinematics/robot_model.h"

namespace busboy {

// Which of the 2 x 2 x 2 closed-form branches a solution comes from: the shoulder's side (the
// sign chosen for joint 1), the wrist's flip (the sign of joint 5) and the elbow (the sign of
// joint 3). Staying in one branch is what keeps an arm in one configuration between targets.
struct IkBranch {
  int shoulder = 1;
  int wrist = 1;
  int elbow = 1;
  friend bool operator==(const IkBranch&, const IkBranch&) = default;
};

struct IkResult {
  // Up to 8 distinct solutions, each angle wrapped to (-pi, pi] (or moved one turn where that is
  // the only way into the limits).
  std::vector<JointVector> solutions;
  std::vector<IkBranch> branches;  // of each solution
  std::string reason;              // why there is none, when there is none
  bool reachable() const { return !solutions.empty(); }
};

// The tool centre point's pose in the table frame.
IkResult inverseKinematics(const RobotModel& model, const Eigen::Isometry3d& tool_in_table);

// Each solution with every angle also one turn away (q +- 2 pi) where the limits allow it.
std::vector<JointVector> turnVariants(const RobotModel& model, const JointVector& q);

// Of all solutions and their turn variants, the one nearest `current` (each joint moved as
// little as possible, which also minimises the leading axis of a movej); nullopt when none.
std::optional<JointVector> nearestSolution(const RobotModel& model, const IkResult& ik,
                                           const JointVector& current);

// The branch joints `q` are in (by solving the pose they reach); nullopt at a singularity where
// no branch reproduces them.
std::optional<IkBranch> branchOf(const RobotModel& model, const JointVector& q);

// The solution of `branch`, with each angle the turn variant nearest `current`; nullopt when that
// branch has no solution within the limits.
std::optional<JointVector> solutionInBranch(const RobotModel& model, const IkResult& ik,
                                            const IkBranch& branch, const JointVector& current);

// The same for the pose alone, solving only that branch (about a fifth of the work of
// inverseKinematics: the planner's moves stay in one branch). Where two branches meet at a
// singularity it returns their common solution, which inverseKinematics lists once, under the
// first branch. Use inverseKinematics for why there is none.
std::optional<JointVector> solveInBranch(const RobotModel& model,
                                         const Eigen::Isometry3d& tool_in_table,
                                         const IkBranch& branch, const JointVector& current);

}  // namespace busboy
