#include "twin_runner.h"

namespace busboy {

TwinRunner::TwinRunner(std::shared_ptr<const CellMotion> motion, const KinematicTimeModel::Parameters& overheads,
                       double real_time_factor)
    : motion_(std::move(motion)),
      clock_(std::make_shared<SimulatedClock>(real_time_factor)),
      arm_(motion_->robot(), motion_->home(), clock_, motion_->limits(), overheads.checkpoint_spacing),
      gripper_(motion_->gripper().stroke, motion_->gripper().settle_s, clock_),
      executor_(*motion_, arm_, gripper_, Workspace{}, 60.0, overheads.checkpoint_spacing),
      runner_(executor_, [clock = clock_] { return clock->now(); }, overheads) {
  (void)gripper_.activate();
}

}  // namespace busboy
