// What can go wrong when an action is executed, as named probabilities and spreads. The
// defaults were chosen so that a run over many scenes fails about as often as the paper's
// physical trials did (Table I: 0 to 3 failures per 3 trials); NoiseModel::off() makes the
// outcome simulator exactly the planned, nominal outcome.
#pragma once

namespace busboy {

struct NoiseModel {
  // Stack: per-axis standard deviation (m) of where a stacked unit lands relative to the plan.
  // The taper of the dishes funnels it into place while the miss is within the target's rim
  // less the moved dish's base radius; beyond that it lands beside the target.
  double stack_placement_sigma = 0.004;
  // Pull: per-axis standard deviation (m) of the dragged stack's end position.
  double pull_end_sigma = 0.004;
  // Pull: standard deviation (rad) of a caged utensil's rotation during the drag.
  double pull_rotation_sigma = 0.03;
  // Grasp: probability that a grasp of a unit fails, base + spread * (lip spread / jaw height)^k,
  // so it rises steeply as the stack's lips approach the limit of what the jaws can clamp.
  double grasp_failure_base = 0.01;
  double grasp_failure_spread = 0.35;
  double grasp_failure_exponent = 4.0;
  // Of the failed grasps, the share that lose the items in transit, off the workspace (a
  // failure); the others slip before the lift and stay where they were.
  double drop_share = 0.4;
  // Multi-object grasp: probability that one of the two units slips out.
  double multi_grasp_slip = 0.15;
  // A utensil grasped on its own slips out with this probability (it stays on the table).
  double utensil_slip = 0.02;
  // When the grasped item sits on others, the item below comes along with this probability,
  // level by level (nested dishes wedge together; fingers reaching into a bowl for what lies in
  // it pinch the bowl's wall too). 0.8 reproduces the paper's Table I, where the Random
  // baseline, which takes the top item of a stack, still brought 1.4 objects per trip to the
  // bin in Tier 2.
  double carry_along = 0.8;

  static NoiseModel off() { return NoiseModel{0.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0}; }
  bool isOff() const {
    return stack_placement_sigma == 0.0 && pull_end_sigma == 0.0 && pull_rotation_sigma == 0.0 &&
           grasp_failure_base == 0.0 && grasp_failure_spread == 0.0 && drop_share == 0.0 &&
           multi_grasp_slip == 0.0 && utensil_slip == 0.0 && carry_along == 0.0;
  }
};

}  // namespace busboy
