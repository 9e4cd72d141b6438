// One action played back over time for the twin's 3D view: the arm follows the joint
// trajectories of the action's motion, the fingers follow the gripper strokes, what the gripper
// closes on rides with the tool until it is released, pulled items slide with the drag, and at
// the end the table shows what the outcome simulator says (carried items in the bin).
#pragma once

#include <vector>

#include "cell_scene.h"
#include "execution/cell_motion.h"
#include "sim/outcome_simulator.h"

namespace busboy {

struct AnimationFrame {
  JointVector joints{};
  double gripper_width = 0.0;
  std::vector<PlacedItem> items;
};

class ActionAnimation {
 public:
  // plan: motion->expand(action, before); outcome: what the simulator did with the action.
  ActionAnimation(const CellMotion& motion, const Action& action, const MotionPlan& plan,
                  const TableState& before, const StepOutcome& outcome, const CellParameters& cell);

  double duration() const { return plan_.duration; }
  // The scene at t seconds into the action (clamped to [0, duration]).
  AnimationFrame at(double t) const;
  // Poses the scene as at(t).
  void apply(CellScene& scene, double t) const;

 private:
  const CellMotion& motion_;
  MotionPlan plan_;
  std::vector<double> step_start_;
  std::vector<PlacedItem> before_;
  std::vector<PlacedItem> mid_;       // after the pull or stack part, before the final grasp
  std::vector<PlacedItem> after_;     // outcome state, binned items in the bin
  std::vector<std::string> lifted_;   // ids the final grasp takes
  std::vector<std::string> stacked_;  // ids a stack move lifts
  std::vector<std::string> pulled_;   // ids a pull drags
  Vec2 pull_displacement_;
  // Step indices (npos when absent): the stack's pick and release, the final grasp's close and
  // release, the pull's drag.
  std::size_t pick_ = 0;
  std::size_t place_ = 0;
  std::size_t grasp_close_ = 0;
  std::size_t grasp_release_ = 0;
  std::size_t drag_ = 0;
};

}  // namespace busboy
