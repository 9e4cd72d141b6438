#include "execution/action_executor.h"

#include "common/format.h"

namespace busboy {
namespace {

std::string where(const Eigen::Vector3d& p) { return formatPoint(p.x(), p.y(), p.z()); }

ExecutionReport failedReport(ExecutionReport report, DeviceStatus status, std::string why) {
  report.completed = false;
  report.status = status;
  report.failure = std::move(why);
  return report;
}

}  // namespace

ActionExecutor::ActionExecutor(const CellMotion& motion, Arm& arm, Gripper& gripper, Workspace workspace,
                               double gripper_force, double checkpoint_spacing)
    : motion_(motion), arm_(arm), gripper_(gripper), workspace_(workspace), force_(gripper_force),
      spacing_(checkpoint_spacing) {}

ExecutionReport ActionExecutor::execute(const Action& action, const TableState& planned_in) {
  ExecutionReport report;
  const MotionPlan plan = motion_.expand(action, planned_in, spacing_);
  report.steps = static_cast<int>(plan.steps.size());
  report.bin_trips = plan.bin_trips;
  if (!plan.feasible) return failedReport(report, DeviceStatus::InvalidCommand, "not executable: " + plan.problem);
  const RobotModel& robot = motion_.robot();
  const MotionLimits& limits = motion_.limits();
  // Check every target before anything moves, so a bad plan never starts half-way.
  for (const MotionStep& step : plan.steps) {
    if (const auto violation = robot.limitViolation(step.end)) {
      return failedReport(report, DeviceStatus::InvalidCommand, step.label + ": target " + *violation);
    }
    const Eigen::Vector3d p = busboy::toolPose(robot, step.end).translation();
    if (!workspace_.contains(p)) {
      return failedReport(report, DeviceStatus::InvalidCommand,
                                   step.label + ": tool target " + where(p) + " is outside the workspace");
    }
  }
  for (const MotionStep& step : plan.steps) {
    DeviceResult result;
    if (std::holds_alternative<JointMove>(step.motion)) {
      result = arm_.moveJoints(step.end, limits.joint_acceleration, limits.joint_speed);
    } else if (const auto* line = std::get_if<LinearMove>(&step.motion)) {
      result = arm_.moveLinear(line->poseAt(line->duration()), limits.linear_acceleration, limits.linear_speed);
    } else {
      const auto& stroke = std::get<GripperStroke>(step.motion);
      result = gripper_.moveTo(stroke.to_width, motion_.gripper().speed, force_, !stroke.during_travel);
    }
    if (!result) {
      (void)arm_.stop();
      return failedReport(report, result.status, step.label + ": " + result.message);
    }
    ++report.steps_sent;
  }
  report.completed = true;
  return report;
}

}  // namespace busboy
