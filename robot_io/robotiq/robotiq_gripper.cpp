#include "robotiq/robotiq_gripper.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kGraspMinWidth = 0.001;  // m: a close to less is a full close, not a grasp

}  // namespace

RobotiqGripper::RobotiqGripper(std::unique_ptr<RobotiqLink> link, RobotiqGripperOptions options,
                               RobotiqCalibration calibration)
    : link_(std::move(link)), options_(options), calibration_(calibration) {
  if (!link_) throw std::invalid_argument("Robotiq gripper: no link given");
  if (!(options_.squeeze >= 0.0 && options_.squeeze <= 0.02)) {
    throw std::invalid_argument("Robotiq gripper: squeeze " + std::to_string(options_.squeeze) +
                                " m is not in [0, 0.02] m");
  }
}

std::string RobotiqGripper::where() const { return "Robotiq gripper (" + link_->describe() + ")"; }

RobotiqCalibration RobotiqGripper::calibration() const {
  std::lock_guard lock(mutex_);
  return calibration_;
}

DeviceResult RobotiqGripper::readStatus(RobotiqStatus& status) const {
  RobotiqStatus s;
  DeviceResult r = link_->read(s);
  if (!r) return r;
  std::lock_guard lock(mutex_);
  newest_ = s;
  newest_stamp_ = DeviceClock::now();
  status = s;
  return r;
}

DeviceResult RobotiqGripper::send(const RobotiqActionRequest& request) {
  {
    std::lock_guard lock(mutex_);
    last_request_ = request;
  }
  return link_->write(request);
}

GripperState RobotiqGripper::state() const {
  RobotiqStatus ignored;
  const DeviceResult r = readStatus(ignored);
  std::lock_guard lock(mutex_);
  GripperState g;
  if (newest_) {
    const RobotiqStatus& s = *newest_;
    g.width = calibration_.widthAt(s.position);
    g.object = s.object;
    g.active = s.activation == RobotiqActivation::Active;
    g.stamp = newest_stamp_;
    if (s.fault != 0) {
      g.status = DeviceStatus::Fault;
      g.fault = describeRobotiqFault(s.fault);
    } else {
      g.status = g.active ? DeviceStatus::Ok : DeviceStatus::NotReady;
    }
  }
  if (!r) g.status = r.status;  // the newest values known, but the gripper did not answer now
  return g;
}

template <typename Done>
DeviceResult RobotiqGripper::pollUntil(Done done, std::chrono::milliseconds timeout,
                                       const char* what, const std::stop_token& stop,
                                       std::uint64_t generation) {
  const auto deadline = Clock::now() + timeout;
  RobotiqStatus s;
  // Bounded by the deadline: every pass reads once and sleeps one poll period.
  while (true) {
    if (stop.stop_requested() || stop_generation_.load() != generation) {
      RobotiqActionRequest hold;
      {
        std::lock_guard lock(mutex_);
        hold = last_request_;
      }
      hold.go_to = false;
      // A stop() racing the request may have been overtaken by it: hold again, then report.
      const DeviceResult held = send(hold);
      return DeviceResult::failed(
          DeviceStatus::Cancelled,
          where() + ": " + what + " stopped on request" +
              (held ? std::string() : " (holding the fingers failed: " + held.message + ")"));
    }
    if (DeviceResult r = readStatus(s); !r) return r;
    // Any fault now refers to this request (a reset cleared the old ones; 0x05 and 0x07 refuse
    // the request just sent), so even the minor ones end the wait.
    if (s.fault != 0) {
      return DeviceResult::failed(
          DeviceStatus::Fault, where() + ": " + what + ": fault " + describeRobotiqFault(s.fault));
    }
    if (done(s)) return DeviceResult::ok();
    if (Clock::now() >= deadline) {
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  where() + ": " + what + " did not finish within " +
                                      std::to_string(timeout.count()) + " ms (STA " +
                                      std::to_string(static_cast<int>(s.activation)) + ", OBJ " +
                                      std::to_string(objectStatusCode(s.object)) + ", POS " +
                                      std::to_string(s.position) + ")");
    }
    std::this_thread::sleep_for(options_.poll_period);
  }
}

DeviceResult RobotiqGripper::activate() {
  const std::uint64_t generation = stop_generation_.load();
  // No stop token here; stop() still ends the activation (devices.h: whatever command runs).
  const std::stop_token never;
  const auto started = Clock::now();
  if (DeviceResult r = send(RobotiqActionRequest{}); !r) return r;
  // A reset clears any fault: wait for it without treating the old fault as a failure.
  RobotiqStatus s;
  const auto reset_deadline = started + options_.activation_timeout;
  while (true) {
    if (DeviceResult r = readStatus(s); !r) return r;
    if (s.activation == RobotiqActivation::Reset && !s.activated) break;
    if (Clock::now() >= reset_deadline) {
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  where() + ": reset (rACT 0) not seen within " +
                                      std::to_string(options_.activation_timeout.count()) +
                                      " ms (STA " + std::to_string(static_cast<int>(s.activation)) +
                                      ")");
    }
    std::this_thread::sleep_for(options_.poll_period);
  }
  RobotiqActionRequest on;
  on.activate = true;
  if (DeviceResult r = send(on); !r) return r;
  const auto left =
      std::max(std::chrono::milliseconds(0),
               options_.activation_timeout -
                   std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started));
  return pollUntil(
      [](const RobotiqStatus& st) {
        return st.activated && st.activation == RobotiqActivation::Active;
      },
      left, "activation", never, generation);
}

DeviceResult RobotiqGripper::resetFault() {
  // Re-activating moves the fingers through their whole stroke: what they hold would fall. An
  // active gripper without a fault (the arm's fault being acknowledged) is left as it is.
  const GripperState now = state();
  if (now.active && now.status == DeviceStatus::Ok) return DeviceResult::ok();
  return activate();
}

DeviceResult RobotiqGripper::stop() {
  stop_generation_.fetch_add(1);
  RobotiqActionRequest hold;
  {
    std::lock_guard lock(mutex_);
    hold = last_request_;
  }
  if (!hold.activate) return DeviceResult::ok();  // not activated: nothing moves
  hold.go_to = false;
  return send(hold);
}

DeviceResult RobotiqGripper::moveToCount(std::uint8_t count, std::uint8_t speed, std::uint8_t force,
                                         FingerWait wait, const std::stop_token& stop,
                                         std::uint64_t generation) {
  RobotiqActionRequest go;
  go.activate = true;
  go.go_to = true;
  go.position = count;
  go.speed = speed;
  go.force = force;
  if (DeviceResult r = send(go); !r) return r;
  if (wait == FingerWait::Return) return DeviceResult::ok();
  // The echo of rPR tells that the gripper took this request, not the previous one's gOBJ.
  return pollUntil(
      [count](const RobotiqStatus& st) {
        return st.requested_position == count && st.object != GripperObjectStatus::Moving;
      },
      options_.motion_timeout, "move", stop, generation);
}

DeviceResult RobotiqGripper::moveTo(double width, double speed, double force, FingerWait wait,
                                    std::stop_token stop) {
  const std::uint64_t generation = stop_generation_.load();
  const RobotiqCalibration cal = calibration();
  std::uint8_t speed_count = 0, force_count = 0;
  try {
    cal.countFor(width);  // refuses an opening out of range before anything moves
    speed_count = robotiqSpeedCount(speed);
    force_count = robotiqForceCount(force);
  } catch (const std::invalid_argument& e) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, where() + ": moveTo: " + e.what());
  }
  RobotiqStatus s;
  if (DeviceResult r = readStatus(s); !r) return r;
  if (robotiqFaultBlocksMotion(s.fault)) {
    return DeviceResult::failed(DeviceStatus::Fault,
                                where() + ": moveTo: fault " + describeRobotiqFault(s.fault));
  }
  if (s.activation != RobotiqActivation::Active) {
    return DeviceResult::failed(DeviceStatus::NotReady,
                                where() + ": moveTo: not activated (STA " +
                                    std::to_string(static_cast<int>(s.activation)) + ")");
  }
  double target = width;
  // Closing, or holding at the opening already reached (a multi-object grasp as wide as the
  // stroke: the fingers touch both items at once), as the cell's plans mean it.
  if (wait == FingerWait::UntilStopped && width > kGraspMinWidth &&
      width <= cal.widthAt(s.position) + 1e-9) {
    // Never more than half the width: a thin wall is still closed on short of fully shut.
    target = width - std::min(options_.squeeze, width / 2.0);
  }
  return moveToCount(cal.countFor(target), speed_count, force_count, wait, stop, generation);
}

RobotiqCalibrationResult RobotiqGripper::calibrate() {
  const std::uint64_t generation = stop_generation_.load();
  const std::stop_token never;
  RobotiqStatus s;
  if (DeviceResult r = readStatus(s); !r) return {r, std::nullopt};
  if (s.activation != RobotiqActivation::Active) {
    return {DeviceResult::failed(DeviceStatus::NotReady, where() + ": calibrate: not activated"),
            std::nullopt};
  }
  // Fastest and softest: the ends are measured, nothing is gripped.
  RobotiqStatus open, closed;
  if (DeviceResult r = moveToCount(0, 255, 0, FingerWait::UntilStopped, never, generation); !r)
    return {r, std::nullopt};
  if (DeviceResult r = readStatus(open); !r) return {r, std::nullopt};
  if (DeviceResult r = moveToCount(255, 255, 0, FingerWait::UntilStopped, never, generation); !r)
    return {r, std::nullopt};
  if (DeviceResult r = readStatus(closed); !r) return {r, std::nullopt};
  try {
    const RobotiqCalibration measured = RobotiqCalibration::fromStatus(open, closed);
    std::lock_guard lock(mutex_);
    calibration_ = measured;
    return {DeviceResult::ok(), measured};
  } catch (const std::invalid_argument& e) {
    return {DeviceResult::failed(DeviceStatus::Fault, where() + ": calibrate: " + e.what()),
            std::nullopt};
  }
}

}  // namespace busboy
