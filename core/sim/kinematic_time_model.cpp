#include "sim/kinematic_time_model.h"

#include <stdexcept>

namespace busboy {

KinematicTimeModel::KinematicTimeModel(std::shared_ptr<const CellMotion> motion,
                                       const Parameters& parameters)
    : motion_(std::move(motion)), p_(parameters) {
  if (!motion_) throw std::invalid_argument("KinematicTimeModel needs a cell motion model");
  if (p_.sensing_s < 0.0 || p_.planning_s < 0.0 || p_.bin_delay_s < 0.0) {
    throw std::invalid_argument("KinematicTimeModel: overheads and delays must not be negative");
  }
}

Result<double> KinematicTimeModel::seconds(const Action& action, const TableState& before) const {
  const Result<MotionTiming> plan = motion_->time(action, before);
  if (!plan)
    return Result<double>::refused("the arm cannot execute " + describe(action) + ": " +
                                   plan.reason);
  return Result<double>::success(p_.actionSeconds(plan->duration, plan->bin_trips));
}

double KinematicTimeModel::leastSeconds(ActionKind kind) const {
  return p_.actionSeconds(motion_->leastDuration(kind), endsInGrasp(kind) ? 1 : 0);
}

}  // namespace busboy
