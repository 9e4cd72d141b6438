#include "execution/action_executor.h"

#include "common/format.h"

namespace busboy {
namespace {

std::string where(const Eigen::Vector3d& p) { return formatPoint(p.x(), p.y(), p.z()); }

ExecutionStatus statusOfDevice(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Cancelled: return ExecutionStatus::Cancelled;
    case DeviceStatus::Timeout: return ExecutionStatus::TimedOut;
    case DeviceStatus::InvalidCommand:
    case DeviceStatus::Busy: return ExecutionStatus::Failed;
    default: return ExecutionStatus::Aborted;
  }
}

bool isGripperStep(const MotionStep& step) {
  return std::holds_alternative<GripperStroke>(step.motion);
}

}  // namespace

std::string_view toString(ExecutionStatus status) {
  switch (status) {
    case ExecutionStatus::Succeeded: return "succeeded";
    case ExecutionStatus::Cancelled: return "cancelled";
    case ExecutionStatus::TimedOut: return "timed out";
    case ExecutionStatus::Aborted: return "aborted";
    case ExecutionStatus::Failed: return "failed";
  }
  return "unknown";
}

ActionExecutor::ActionExecutor(const CellMotion& motion, Arm& arm, Gripper& gripper)
    : motion_(motion), arm_(arm), gripper_(gripper) {}

DeviceResult ActionExecutor::send(const MotionStep& step, std::stop_token stop) {
  const MotionLimits& limits = motion_.limits();
  if (std::holds_alternative<JointMove>(step.motion)) {
    return arm_.moveJoints(step.end, limits.joint_acceleration, limits.joint_speed,
                           std::move(stop));
  }
  if (const auto* line = std::get_if<LinearMove>(&step.motion)) {
    return arm_.moveLinear(line->poseAt(line->duration()), limits.linear_acceleration,
                           limits.linear_speed, std::move(stop));
  }
  const auto& stroke = std::get<GripperStroke>(step.motion);
  return gripper_.moveTo(stroke.to_width, motion_.gripper().speed, motion_.gripper().force,
                         stroke.during_travel ? FingerWait::Return : FingerWait::UntilStopped,
                         std::move(stop));
}

void ActionExecutor::retreat(const MotionPlan& plan, int close_index) {
  const MotionLimits& limits = motion_.limits();
  (void)gripper_.moveTo(motion_.gripper().stroke, motion_.gripper().speed, motion_.gripper().force,
                        FingerWait::UntilStopped, {});
  for (int i = close_index - 1; i >= 0; --i) {
    if (!std::holds_alternative<JointMove>(plan.steps[static_cast<std::size_t>(i)].motion))
      continue;
    const Eigen::Isometry3d above =
        busboy::toolPose(motion_.robot(), plan.steps[static_cast<std::size_t>(i)].end);
    (void)arm_.moveLinear(above, limits.linear_acceleration, limits.linear_speed, {});
    return;
  }
}

ExecutionResult ActionExecutor::execute(const Action& action, const TableState& planned_in,
                                        ExecutionControl* control, const StepCallback& on_step,
                                        const HoldCallback& on_hold) {
  ExecutionResult result;
  const auto stop_at = [&](int index, std::string label, ExecutionStatus status, std::string why) {
    result.status = status;
    result.stopped_at = index;
    result.step = std::move(label);
    result.message = std::move(why);
    return result;
  };
  const Result<MotionPlan> expanded = motion_.expand(action, planned_in);
  if (!expanded)
    return stop_at(0, "", ExecutionStatus::Failed, "not executable: " + expanded.reason);
  const MotionPlan& plan = *expanded;
  result.steps = static_cast<int>(plan.steps.size());
  const RobotModel& robot = motion_.robot();
  // Check every target before anything moves, so a bad plan never starts half-way.
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const MotionStep& step = plan.steps[i];
    std::optional<std::string> problem;
    if (const auto violation = robot.limitViolation(step.end)) {
      problem = step.label + ": target " + *violation;
    } else if (const Eigen::Vector3d p = busboy::toolPose(robot, step.end).translation();
               !motion_.workspace().contains(p)) {
      problem = step.label + ": tool target " + where(p) + " is outside the workspace";
    }
    if (problem) return stop_at(static_cast<int>(i), step.label, ExecutionStatus::Failed, *problem);
  }
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const MotionStep& step = plan.steps[i];
    const int index = static_cast<int>(i);
    const auto stopped = [&](ExecutionStatus status, std::string why) {
      (void)arm_.stop();
      (void)gripper_.stop();  // holds what it has
      return stop_at(index, step.label, status, std::move(why));
    };
    DeviceResult sent;
    for (;;) {
      std::optional<ExecutionControl::Command> command;
      if (control) {
        command = control->beginCommand(on_hold);
        if (!command)
          return stopped(ExecutionStatus::Cancelled, step.label + ": aborted by the operator");
      }
      sent = send(step, command ? command->token : std::stop_token{});
      // A pause cancels the command in progress: resumed, it is sent again from where the
      // devices hold, and the action goes on as planned.
      if (sent.status == DeviceStatus::Cancelled && control && control->pausedSince(*command))
        continue;
      break;
    }
    if (!sent) {
      const std::string device = isGripperStep(step) ? "gripper" : "arm";
      if (sent.status == DeviceStatus::Cancelled) {
        return stopped(ExecutionStatus::Cancelled,
                       step.label + ": " + device + " stopped: " + sent.message);
      }
      result.fault = DeviceFault{device, sent.status, sent.message};
      return stopped(statusOfDevice(sent.status), step.label + ": " + result.fault->describe());
    }
    ++result.steps_done;
    if (step.label == "to bin") ++result.bin_trips;
    if (on_step) on_step(StepProgress{index, result.steps, &step});
    const auto* stroke = std::get_if<GripperStroke>(&step.motion);
    if (stroke && stroke->grasps && !gripper_.state().holding()) {
      result.empty_grasp = true;
      retreat(plan, index);
      return stop_at(index, step.label, ExecutionStatus::Failed,
                     step.label + ": the fingers closed on nothing (empty grasp)");
    }
  }
  result.bin_trips = plan.bin_trips;
  return result;
}

}  // namespace busboy
