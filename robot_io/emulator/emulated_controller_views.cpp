// The emulated controller as its interfaces see it (primary, dashboard) and its faults.
#include "emulator/emulated_controller.h"

namespace busboy {

RobotModeData EmulatedController::modeData() const {
  const std::lock_guard lock(mutex_);
  RobotModeData m;
  m.timestamp = static_cast<std::uint64_t>(snapshot_.time * 1e6);
  m.real_robot_connected = options_.real_robot;
  m.real_robot_enabled = snapshot_.robot_mode == UrRobotMode::Running;
  m.robot_power_on =
      snapshot_.robot_mode == UrRobotMode::Idle || snapshot_.robot_mode == UrRobotMode::Running;
  m.emergency_stopped = estop_pressed_;
  m.protective_stopped = snapshot_.safety_mode == UrSafetyMode::ProtectiveStop;
  m.program_running = snapshot_.program_running;
  m.robot_mode = static_cast<std::int8_t>(snapshot_.robot_mode);
  m.target_speed_fraction = snapshot_.speed_slider;
  m.speed_scaling = 1.0;
  m.target_speed_fraction_limit = 1.0;
  return m;
}

JointData EmulatedController::jointData() const {
  const std::lock_guard lock(mutex_);
  JointData joints;
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    JointState& j = joints[i];
    j.q_actual = snapshot_.q[i];
    j.q_target = snapshot_.target_q[i];
    j.qd_actual = snapshot_.qd[i];
    j.voltage = 48.0f;
    j.motor_temperature = 32.0f;
    j.micro_temperature = 38.0f;
    j.joint_mode = snapshot_.robot_mode == UrRobotMode::Running ? 253 : 239;  // running / power off
  }
  return joints;
}

KinematicsInfo EmulatedController::kinematics() const {
  KinematicsInfo k;
  const UrParameters& p = robot_.parameters();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    k.dh_a[i] = p.a[i];
    k.dh_d[i] = p.d[i];
    k.dh_alpha[i] = p.alpha[i];
    k.dh_theta[i] = 0.0;
    k.checksum[i] = 0x5a17c0deu + static_cast<std::uint32_t>(i);
  }
  k.calibration_status = 2;  // linearised, as a calibrated robot reports
  return k;
}

std::vector<KeyMessage> EmulatedController::takeMessages() {
  const std::lock_guard lock(mutex_);
  std::vector<KeyMessage> out;
  out.swap(messages_);
  return out;
}

DashboardView EmulatedController::dashboardView() const {
  const std::lock_guard lock(mutex_);
  DashboardView v;
  v.robot_mode = snapshot_.robot_mode;
  v.safety_mode = snapshot_.safety_mode;
  v.program_state = snapshot_.program_running ? UrProgramState::Playing : UrProgramState::Stopped;
  v.remote_control = true;
  return v;
}

DashboardOutcome EmulatedController::dashboardAction(const DashboardRequest& request) {
  const double t = snapshot().time;
  switch (request.command) {
    case DashboardCommand::PowerOn: {
      const std::lock_guard lock(mutex_);
      if (!estop_pressed_ && snapshot_.robot_mode == UrRobotMode::PowerOff) {
        snapshot_.robot_mode = UrRobotMode::Booting;
        powering_at_ = t + kEmulatedPowerOnSeconds;
      }
      return DashboardOutcome::Done;
    }
    case DashboardCommand::PowerOff: {
      stopProgramFromPendant();
      const std::lock_guard lock(mutex_);
      snapshot_.robot_mode = UrRobotMode::PowerOff;
      powering_at_.reset();
      releasing_at_.reset();
      return DashboardOutcome::Done;
    }
    case DashboardCommand::BrakeRelease: {
      const std::lock_guard lock(mutex_);
      if (!estop_pressed_ && snapshot_.robot_mode == UrRobotMode::Idle)
        releasing_at_ = t + kEmulatedBrakeReleaseSeconds;
      return DashboardOutcome::Done;
    }
    case DashboardCommand::UnlockProtectiveStop: {
      {
        const std::lock_guard lock(mutex_);
        if (snapshot_.safety_mode != UrSafetyMode::ProtectiveStop) return DashboardOutcome::Done;
        if (protective_since_ && t - *protective_since_ < kProtectiveStopUnlockDelay)
          return DashboardOutcome::TooSoonAfterStop;
      }
      (void)arm_->resetFault();
      return DashboardOutcome::Done;
    }
    case DashboardCommand::Stop: {
      const bool running = snapshot().program_running;
      if (!running) return DashboardOutcome::Failed;
      stopProgramFromPendant();
      return DashboardOutcome::Done;
    }
    case DashboardCommand::Play:
    case DashboardCommand::Pause:
      return DashboardOutcome::Failed;  // no .urp program: busboy sends its own
    case DashboardCommand::Load: return DashboardOutcome::FileNotFound;
    default: return DashboardOutcome::Done;  // popups, restart safety, shutdown: nothing to do here
  }
}

void EmulatedController::protectiveStop() { arm_->injectFault(DeviceStatus::ProtectiveStop, 0.0); }

void EmulatedController::protectiveStopDuringMove(int n, double after_s) {
  const std::lock_guard lock(mutex_);
  stop_move_ = n;
  stop_after_s_ = after_s;
}

void EmulatedController::emergencyStop() {
  arm_->injectFault(DeviceStatus::EmergencyStop, 0.0);
  const std::lock_guard lock(mutex_);
  estop_pressed_ = true;
  releasing_at_.reset();
  if (snapshot_.robot_mode == UrRobotMode::Running)
    snapshot_.robot_mode = UrRobotMode::Idle;  // brakes on
}

void EmulatedController::releaseEmergencyStop() {
  arm_->releaseEmergencyStop();
  (void)arm_->resetFault();
  const std::lock_guard lock(mutex_);
  estop_pressed_ = false;
}

void EmulatedController::stopProgramFromPendant() {
  const std::lock_guard lock(program_mutex_);
  if (program_.joinable()) {
    program_.request_stop();
    (void)arm_->stop();
    program_.join();
  }
}

}  // namespace busboy
