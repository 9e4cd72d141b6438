#include "ur/ur_arm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "common/format.h"
#include "common/log.h"
#include "dashboard/dashboard_modes.h"
#include "rtde/rtde_data_package.h"
#include "urscript/move_script.h"

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::microseconds(500);
// A program that ended without reaching is judged after this grace, so that a protective stop
// the same sample reports as "stopped" is seen as the stop it is.
constexpr auto kEndGrace = std::chrono::milliseconds(60);

JointVector jointsOf(const RtdeDataPackage& p) {
  const std::array<double, 6>& q = p.getVector6d("actual_q");
  JointVector out{};
  std::copy(q.begin(), q.end(), out.begin());
  return out;
}

RobotMode coarse(UrRobotMode mode) {
  switch (mode) {
    case UrRobotMode::NoController:
    case UrRobotMode::Disconnected: return RobotMode::Disconnected;
    case UrRobotMode::ConfirmSafety:
    case UrRobotMode::Booting:
    case UrRobotMode::UpdatingFirmware: return RobotMode::Booting;
    case UrRobotMode::PowerOff: return RobotMode::PowerOff;
    case UrRobotMode::PowerOn:
    case UrRobotMode::Idle:
    case UrRobotMode::Backdrive: return RobotMode::Idle;
    case UrRobotMode::Running: return RobotMode::Running;
  }
  return RobotMode::Disconnected;
}

SafetyMode coarse(UrSafetyMode mode) {
  switch (mode) {
    case UrSafetyMode::Normal: return SafetyMode::Normal;
    case UrSafetyMode::Reduced: return SafetyMode::Reduced;
    case UrSafetyMode::ProtectiveStop: return SafetyMode::ProtectiveStop;
    case UrSafetyMode::SafeguardStop:
    case UrSafetyMode::AutomaticModeSafeguardStop:
    case UrSafetyMode::SystemThreePositionEnablingStop:
    case UrSafetyMode::TpThreePositionEnablingStop:
    case UrSafetyMode::ImmiSafeguardStop:
    case UrSafetyMode::ProfisafeAutomaticModeSafeguardStop:
    case UrSafetyMode::ProfisafeSafeguardStop:
    case UrSafetyMode::SafetyApiSafeguardStop: return SafetyMode::SafeguardStop;
    case UrSafetyMode::SystemEmergencyStop:
    case UrSafetyMode::RobotEmergencyStop:
    case UrSafetyMode::ImmiEmergencyStop:
    case UrSafetyMode::ProfisafeEmergencyStop: return SafetyMode::EmergencyStop;
    default: return SafetyMode::Fault;
  }
}

// The status a safety mode stops motion with; Ok when it allows motion.
DeviceStatus statusOf(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Normal:
    case SafetyMode::Reduced: return DeviceStatus::Ok;
    case SafetyMode::ProtectiveStop:
    case SafetyMode::SafeguardStop: return DeviceStatus::ProtectiveStop;
    case SafetyMode::EmergencyStop: return DeviceStatus::EmergencyStop;
    case SafetyMode::Fault: return DeviceStatus::Fault;
  }
  return DeviceStatus::Fault;
}

struct Sample {
  JointVector q{};
  RobotMode robot = RobotMode::Disconnected;
  UrRobotMode ur_robot = UrRobotMode::Disconnected;
  SafetyMode safety = SafetyMode::Normal;
  UrSafetyMode ur_safety = UrSafetyMode::Normal;
  std::uint32_t runtime_state = 1;
  double slider = 1.0;
  std::int32_t started = 0;
  std::int32_t reached = 0;
  Clock::time_point at{};
};

std::optional<Sample> sampleOf(const UrConnection& connection) {
  const auto latest = connection.latest();
  if (!latest) return std::nullopt;
  const RtdeDataPackage& p = *latest->package;
  Sample s;
  s.q = jointsOf(p);
  s.ur_robot = robotModeFromNumber(p.getInt32("robot_mode")).value_or(UrRobotMode::Disconnected);
  s.ur_safety = safetyModeFromNumber(p.getInt32("safety_mode")).value_or(UrSafetyMode::Fault);
  s.robot = coarse(s.ur_robot);
  s.safety = coarse(s.ur_safety);
  s.runtime_state = p.getUInt32("runtime_state");
  s.slider = p.getDouble("target_speed_fraction");
  s.started = p.getInt32("output_int_register_" + std::to_string(kMoveStartedRegister));
  s.reached = p.getInt32("output_int_register_" + std::to_string(kMoveReachedRegister));
  s.at = latest->at;
  return s;
}

double largestJointStep(const JointVector& a, const JointVector& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < kArmJoints; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Move ids differ from any a previous session left in the registers.
std::int32_t firstMoveId() {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(
      std::chrono::system_clock::now().time_since_epoch());
  return static_cast<std::int32_t>((s.count() % 1000000) * 1000 + 1);
}

}  // namespace

UrArm::UrArm(UrConnection& connection, RobotModel model, UrArmOptions options)
    : connection_(connection),
      model_(std::move(model)),
      options_(options),
      next_id_(firstMoveId()) {
  (void)setSpeedFraction(options_.speed_fraction);
}

ArmState UrArm::state() const {
  ArmState s;
  s.stamp = DeviceClock::now();
  s.speed_fraction = fraction_.load();
  const std::optional<Sample> sample = sampleOf(connection_);
  if (!sample || connection_.lost()) {
    s.status = sample ? DeviceStatus::ConnectionLost : DeviceStatus::NotConnected;
    if (sample) s.joints = sample->q;
    s.tool_pose = toolPose(model_, s.joints);
    return s;
  }
  s.joints = sample->q;
  s.tool_pose = toolPose(model_, sample->q);
  s.robot_mode = sample->robot;
  s.safety_mode = sample->safety;
  s.speed_fraction = sample->slider;
  s.moving = moving_.load();
  const DeviceStatus safety = statusOf(sample->safety);
  s.status = safety != DeviceStatus::Ok            ? safety
             : sample->robot != RobotMode::Running ? DeviceStatus::NotReady
                                                   : DeviceStatus::Ok;
  return s;
}

DeviceResult UrArm::ready() const {
  const ArmState s = state();
  if (s.status == DeviceStatus::Ok) return DeviceResult::ok();
  if (s.status == DeviceStatus::ConnectionLost) {
    return DeviceResult::failed(s.status,
                                "the link to the controller is lost: " + connection_.lostReason());
  }
  if (s.status == DeviceStatus::NotReady) {
    return DeviceResult::failed(
        s.status, "the robot is " + std::string(toString(s.robot_mode)) + ", not running");
  }
  return DeviceResult::failed(s.status, "the robot is in " + std::string(toString(s.safety_mode)));
}

DeviceResult UrArm::moveJoints(const JointVector& target, double acceleration, double speed,
                               std::stop_token stop) {
  if (auto why = model_.limitViolation(target))
    return DeviceResult::failed(DeviceStatus::InvalidCommand, *why);
  if (DeviceResult r = ready(); !r) return r;
  const std::int32_t id = next_id_++;
  std::string program;
  try {
    program = movejProgram(id, target, {acceleration, speed});
  } catch (const std::invalid_argument& e) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, e.what());
  }
  const double way = largestJointStep(state().joints, target);
  return run(program, id, &target, nullptr, way / speed + speed / acceleration, stop);
}

DeviceResult UrArm::moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed,
                               std::stop_token stop) {
  if (DeviceResult r = ready(); !r) return r;
  const std::int32_t id = next_id_++;
  // URScript takes the pose in the base frame, of the TCP the program sets.
  const Eigen::Isometry3d in_base = model_.baseInTable().inverse() * target;
  std::string program;
  try {
    program = movelProgram(id, in_base, {acceleration, speed}, model_.flangeToTool());
  } catch (const std::invalid_argument& e) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand, e.what());
  }
  const double way = (state().tool_pose.translation() - target.translation()).norm();
  return run(program, id, nullptr, &target, way / speed + speed / acceleration, stop);
}

DeviceResult UrArm::halt(std::string why) {
  (void)connection_.sendScript(stopProgram(options_.stop_deceleration));
  return DeviceResult::failed(DeviceStatus::Cancelled, std::move(why));
}

DeviceResult UrArm::run(const std::string& program, std::int32_t id, const JointVector* joints,
                        const Eigen::Isometry3d* pose, double expected_s, std::stop_token stop) {
  const unsigned stops_at_start = stops_.load();
  const std::optional<Sample> before = sampleOf(connection_);
  if (!before)
    return DeviceResult::failed(DeviceStatus::NotConnected, "no RTDE data from the controller yet");
  (void)connection_.takeMessages();
  moving_ = true;
  struct Moving {
    std::atomic<bool>& flag;
    ~Moving() { flag = false; }
  } moving{moving_};

  const Clock::time_point sent = Clock::now();
  if (NetResult r = connection_.sendScript(program); !r.ok()) {
    return DeviceResult::failed(DeviceStatus::ConnectionLost, "sending the move: " + r.message);
  }
  // Generous: the slider may be low, the controller busy; a move never hangs for good.
  const double fraction = std::max(0.01, fraction_.load());
  const auto deadline =
      sent + std::chrono::duration_cast<Clock::duration>(
                 std::chrono::duration<double>(3.0 * expected_s / fraction + 5.0));
  bool started = false, moved = false;
  std::optional<Clock::time_point> ended_at;
  for (;;) {
    std::this_thread::sleep_for(kPoll);
    if (stop.stop_requested() || stops_.load() != stops_at_start)
      return halt("the move stopped on request");
    if (connection_.lost()) {
      return DeviceResult::failed(
          DeviceStatus::ConnectionLost,
          "the link to the controller was lost during the move: " + connection_.lostReason());
    }
    const std::optional<Sample> s = sampleOf(connection_);
    if (!s || s->at <= sent) continue;  // nothing newer than the program yet
    if (const DeviceStatus safety = statusOf(s->safety); safety != DeviceStatus::Ok) {
      return DeviceResult::failed(safety,
                                  std::string(dashboardName(s->ur_safety)) + " during the move");
    }
    if (!moved && largestJointStep(s->q, before->q) > 1e-6) {
      moved = true;
      last_latency_ = std::chrono::duration<double>(s->at - sent).count();
    }
    if (s->started == id) started = true;
    if (s->reached == id) {
      if (joints && largestJointStep(s->q, *joints) > options_.joint_tolerance) {
        return DeviceResult::failed(DeviceStatus::Fault,
                                    "the controller ended the move " +
                                        formatFixed(largestJointStep(s->q, *joints), 4) +
                                        " rad from its target");
      }
      if (pose) {
        const double off = (toolPose(model_, s->q).translation() - pose->translation()).norm();
        if (off > options_.position_tolerance) {
          return DeviceResult::failed(
              DeviceStatus::Fault,
              "the controller ended the move " + formatMetres(off) + " from its target");
        }
      }
      return DeviceResult::ok();
    }
    if (started && s->runtime_state == 1) {
      if (!ended_at) ended_at = Clock::now();
      if (Clock::now() - *ended_at > kEndGrace) {
        return DeviceResult::failed(
            DeviceStatus::Fault,
            "the program was stopped on the controller (the pendant or the dashboard) "
            "before the arm reached the target");
      }
    }
    if (!started && Clock::now() - sent > options_.start_timeout) {
      for (const KeyMessage& m : connection_.takeMessages()) {
        if (m.title == "RUNTIME_EXCEPTION" || m.title.find("EXCEPTION") != std::string::npos ||
            m.title.find("ERROR") != std::string::npos) {
          return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                      "the controller refused the move: " + m.text);
        }
      }
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  "the controller did not start the move within " +
                                      std::to_string(options_.start_timeout.count()) + " ms");
    }
    if (Clock::now() > deadline) {
      (void)halt("");
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  "the move did not end in the time it should take");
    }
  }
}

DeviceResult UrArm::stop() {
  ++stops_;
  if (!connection_.connected())
    return DeviceResult::failed(DeviceStatus::NotConnected, "not connected");
  if (NetResult r = connection_.sendScript(stopProgram(options_.stop_deceleration)); !r.ok()) {
    return DeviceResult::failed(DeviceStatus::ConnectionLost, "sending stopj: " + r.message);
  }
  return DeviceResult::ok();
}

DeviceResult UrArm::setSpeedFraction(double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    return DeviceResult::failed(DeviceStatus::InvalidCommand,
                                "speed fraction " + std::to_string(fraction) + " outside (0, 1]");
  }
  fraction_ = fraction;
  if (!connection_.connected())
    return DeviceResult::failed(DeviceStatus::NotConnected, "not connected");
  if (NetResult r = connection_.setSpeedSlider(fraction); !r.ok()) {
    return DeviceResult::failed(DeviceStatus::ConnectionLost,
                                "setting the speed slider: " + r.message);
  }
  return DeviceResult::ok();
}

DeviceResult UrArm::resetFault() {
  if (!connection_.connected() || connection_.lost()) {
    log(LogLevel::Info, "arm: reconnecting to the controller at " + connection_.options().host);
    if (NetResult r = connection_.reconnect(); !r.ok()) {
      return DeviceResult::failed(DeviceStatus::ConnectionLost, "reconnecting: " + r.message);
    }
    (void)setSpeedFraction(fraction_.load());
  }
  const ArmState s = state();
  if (s.safety_mode == SafetyMode::EmergencyStop) {
    return DeviceResult::failed(DeviceStatus::EmergencyStop,
                                "release the emergency stop button first");
  }
  if (s.safety_mode == SafetyMode::ProtectiveStop || s.safety_mode == SafetyMode::SafeguardStop) {
    if (DeviceResult r = connection_.unlockProtectiveStop(); !r) return r;
  }
  if (state().robot_mode != RobotMode::Running) {
    if (DeviceResult r = connection_.bringUp(std::chrono::seconds(20)); !r) return r;
  }
  // The controller has taken the unlock; its state at the controller's rate shows it a few
  // periods later.
  const auto until = Clock::now() + std::chrono::seconds(2);
  DeviceResult r = ready();
  while (!r && Clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    r = ready();
  }
  return r;
}

}  // namespace busboy
