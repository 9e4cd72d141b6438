// Time from the robot's real motion: every action expanded into its UR5 moves and gripper
// strokes (execution/cell_motion.h), plus named overheads per action for sensing (capturing
// and perceiving the table) and planning, plus the paper's bin-distance experiment: a delay
// added in each direction of every trip to the bin.
#pragma once

#include <memory>

#include "execution/cell_motion.h"
#include "sim/time_model.h"

namespace busboy {

class KinematicTimeModel final : public TimeModel {
 public:
  struct Parameters {
    // Overheads per action, seconds. sensing_s is the one calibrated against the paper's
    // Table I (Random policy, all tiers); planning_s is the decision time of the policies.
    double sensing_s = 3.87;
    double planning_s = 0.5;
    double bin_delay_s = 0.0;  // added to and from the bin on every trip, seconds

    // An action's time from its motion: the overheads, the motion, the bin delays.
    double actionSeconds(double motion_s, int bin_trips) const {
      return sensing_s + planning_s + motion_s + 2.0 * bin_delay_s * bin_trips;
    }
  };

  KinematicTimeModel(std::shared_ptr<const CellMotion> motion, const Parameters& parameters);

  std::string_view name() const override { return "kinematic"; }
  // Refused, naming the step, when the arm cannot execute the action.
  Result<double> seconds(const Action& action, const TableState& before) const override;
  // The overheads, the bin delays of a trip, and the motion's least (CellMotion::leastDuration).
  double leastSeconds(ActionKind kind) const override;
  const Parameters& parameters() const { return p_; }
  const CellMotion& motion() const { return *motion_; }

 private:
  std::shared_ptr<const CellMotion> motion_;
  Parameters p_;
};

}  // namespace busboy
