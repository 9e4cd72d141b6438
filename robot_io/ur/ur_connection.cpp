#include "ur/ur_connection.h"

#include <thread>

#include "common/log.h"
#include "dashboard/dashboard_client.h"
#include "primary/primary_client.h"
#include "rtde/rtde_client.h"
#include "rtde/rtde_data_package.h"
#include "urscript/move_script.h"

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;

std::string reg(int n) { return "output_int_register_" + std::to_string(n); }

NetResult failed(NetStatus status, std::string why) { return NetResult{status, std::move(why)}; }

}  // namespace

const std::vector<std::string>& urArmOutputs() {
  static const std::vector<std::string> names{"timestamp",
                                              "actual_q",
                                              "actual_qd",
                                              "actual_TCP_pose",
                                              "target_q",
                                              "robot_mode",
                                              "safety_mode",
                                              "runtime_state",
                                              "speed_scaling",
                                              "target_speed_fraction",
                                              reg(kMoveStartedRegister),
                                              reg(kMoveReachedRegister)};
  return names;
}

const std::vector<std::string>& urArmInputs() {
  static const std::vector<std::string> names{"speed_slider_mask", "speed_slider_fraction"};
  return names;
}

UrConnection::UrConnection(UrConnectionOptions options) : options_(std::move(options)) {}

UrConnection::~UrConnection() { disconnect(); }

NetResult UrConnection::connect() {
  const std::unique_lock links(links_);
  disconnectLocked();
  NetResult r = connectAll();
  if (!r.ok()) {
    disconnectLocked();
    return r;
  }
  const std::lock_guard lock(mutex_);
  connected_ = true;
  return r;
}

NetResult UrConnection::connectAll() {
  const std::string& host = options_.host;
  RtdeClientOptions rtde;
  rtde.host = host;
  rtde.port = options_.ports.rtde;
  rtde.frequency = options_.rtde_frequency;
  rtde.outputs = urArmOutputs();
  rtde.inputs = urArmInputs();
  rtde.timeout = options_.timeout;
  rtde.watchdog_floor = options_.watchdog_floor;
  rtde_ = std::make_unique<RtdeClient>(rtde);
  if (NetResult r = rtde_->connect(); !r.ok())
    return failed(r.status, "RTDE (" + std::to_string(rtde.port) + "): " + r.message);
  secondary_ = std::make_unique<PrimaryClient>();
  if (NetResult r = secondary_->connect(host, options_.ports.secondary, options_.timeout);
      !r.ok()) {
    return failed(r.status, "secondary interface (" + std::to_string(options_.ports.secondary) +
                                "): " + r.message);
  }
  dashboard_ = std::make_unique<DashboardClient>(options_.timeout);
  if (NetResult r = dashboard_->connect(host, options_.ports.dashboard, options_.timeout);
      !r.ok()) {
    return failed(r.status, "dashboard server (" + std::to_string(options_.ports.dashboard) +
                                "): " + r.message);
  }
  // The robot state (with the calibration) comes at 10 Hz, RTDE's data at the controller's rate.
  const auto until = Clock::now() + options_.timeout;
  while (!secondary_->kinematics() || !secondary_->robotMode() || !rtde_->latest()) {
    if (Clock::now() > until) {
      return failed(NetStatus::Timeout,
                    "the controller sent no robot state with its calibration within " +
                        std::to_string(options_.timeout.count()) + " ms");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return {};
}

void UrConnection::disconnect() {
  const std::unique_lock links(links_);
  disconnectLocked();
}

void UrConnection::disconnectLocked() {
  {
    const std::lock_guard lock(mutex_);
    connected_ = false;
  }
  if (rtde_) rtde_->disconnect();
  if (secondary_) secondary_->disconnect();
  if (dashboard_) dashboard_->disconnect();
}

NetResult UrConnection::reconnect() { return connect(); }

bool UrConnection::connected() const {
  const std::lock_guard lock(mutex_);
  return connected_;
}

bool UrConnection::lost() const {
  const std::shared_lock links(links_);
  if (!connected()) return false;
  return rtde_->lost() || secondary_->lost();
}

std::optional<UrConnection::Sample> UrConnection::latest() const {
  const std::shared_lock links(links_, std::try_to_lock);
  if (!links.owns_lock() || !connected()) return std::nullopt;
  auto got = rtde_->latest();
  if (!got) return std::nullopt;
  return Sample{std::make_shared<const RtdeDataPackage>(std::move(got->package)), got->at};
}

NetResult UrConnection::setSpeedSlider(double fraction) {
  const std::shared_lock links(links_);
  if (!connected()) return failed(NetStatus::Closed, "not connected to the controller");
  if (!rtde_->inputRecipe()) return failed(NetStatus::Error, "no RTDE input recipe");
  RtdeDataPackage in(rtde_->inputRecipe());
  in.set("speed_slider_mask", std::uint32_t{1});
  in.set("speed_slider_fraction", fraction);
  return rtde_->send(in);
}

std::string UrConnection::lostReason() const {
  const std::shared_lock links(links_);
  if (!connected()) return "not connected";
  if (rtde_->lost()) return "RTDE: " + rtde_->lostReason();
  if (secondary_->lost()) return "secondary interface: " + secondary_->lostReason();
  return {};
}

NetResult UrConnection::sendScript(const std::string& program) {
  const std::shared_lock links(links_);
  if (!connected()) return failed(NetStatus::Closed, "not connected to the controller");
  return secondary_->sendScript(program, options_.timeout);
}

std::vector<KeyMessage> UrConnection::takeMessages() {
  const std::shared_lock links(links_);
  if (!connected()) return {};
  std::vector<KeyMessage> messages = secondary_->takeKeyMessages();
  for (const KeyMessage& m : messages) {
    const bool error = m.title.find("EXCEPTION") != std::string::npos ||
                       m.title.find("ERROR") != std::string::npos;
    log(error ? LogLevel::Warning : LogLevel::Debug,
        "controller: " + m.title + (m.text.empty() ? "" : ": " + m.text));
  }
  for (const RtdeTextMessage& m : rtde_->takeMessages())
    log(LogLevel::Info, "controller (RTDE): " + m.message);
  return messages;
}

std::optional<KinematicsInfo> UrConnection::kinematics() const {
  const std::shared_lock links(links_);
  if (!secondary_) return std::nullopt;
  const auto k = secondary_->kinematics();
  if (!k) return std::nullopt;
  return k->value;
}

std::optional<RobotModeData> UrConnection::modeData() const {
  const std::shared_lock links(links_);
  if (!secondary_) return std::nullopt;
  const auto m = secondary_->robotMode();
  if (!m) return std::nullopt;
  return m->value;
}

bool UrConnection::realRobot() const {
  const auto m = modeData();
  return !m || m->real_robot_connected;  // unknown counts as real: the careful side
}

std::string UrConnection::controllerVersion() const {
  const std::shared_lock links(links_);
  if (!rtde_) return {};
  const RtdeGetUrControlVersionReply& v = rtde_->controllerVersion();
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.bugfix) +
         "." + std::to_string(v.build);
}

DeviceResult UrConnection::bringUp(std::chrono::milliseconds timeout) {
  const std::shared_lock links(links_);
  if (!connected())
    return DeviceResult::failed(DeviceStatus::NotConnected, "not connected to the controller");
  const auto until = Clock::now() + timeout;
  bool powered = false, released = false;
  for (;;) {
    const DashboardResult<UrRobotMode> mode = dashboard_->robotMode();
    if (!mode.ok())
      return DeviceResult::failed(DeviceStatus::ConnectionLost, "dashboard: " + mode.net.message);
    // Running once RTDE's data says so too: the arm driver reads its state from there.
    const auto latest = rtde_->latest();
    const bool streaming_running = latest && latest->package.getInt32("robot_mode") ==
                                                 static_cast<std::int32_t>(UrRobotMode::Running);
    const DashboardResult<UrSafetyMode> safety = dashboard_->safetyMode();
    if (safety.ok() && (*safety.value == UrSafetyMode::RobotEmergencyStop ||
                        *safety.value == UrSafetyMode::SystemEmergencyStop)) {
      return DeviceResult::failed(DeviceStatus::EmergencyStop,
                                  "an emergency stop is pressed: release it first");
    }
    if (*mode.value == UrRobotMode::Running && streaming_running) return DeviceResult::ok();
    if (*mode.value == UrRobotMode::PowerOff && !powered) {
      log(LogLevel::Info, "arm: powering on");
      if (DashboardAction a = dashboard_->powerOn(); !a.done()) {
        return DeviceResult::failed(DeviceStatus::NotReady,
                                    "power on refused: " + a.reply + a.net.message);
      }
      powered = true;
    } else if (*mode.value == UrRobotMode::Idle && !released) {
      log(LogLevel::Info, "arm: releasing the brakes");
      if (DashboardAction a = dashboard_->brakeRelease(); !a.done()) {
        return DeviceResult::failed(DeviceStatus::NotReady,
                                    "brake release refused: " + a.reply + a.net.message);
      }
      released = true;
    }
    if (Clock::now() > until) {
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  "the robot did not come to RUNNING (it is " +
                                      std::string(dashboardName(*mode.value)) + ")");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

DeviceResult UrConnection::unlockProtectiveStop() {
  const std::shared_lock links(links_);
  if (!connected())
    return DeviceResult::failed(DeviceStatus::NotConnected, "not connected to the controller");
  (void)dashboard_->closeSafetyPopup();
  const DashboardAction a = dashboard_->unlockProtectiveStop();
  if (!a.ok())
    return DeviceResult::failed(DeviceStatus::ConnectionLost, "dashboard: " + a.net.message);
  if (a.value->outcome == DashboardOutcome::TooSoonAfterStop) {
    return DeviceResult::failed(
        DeviceStatus::ProtectiveStop,
        "the controller unlocks a protective stop only 5 s after it: acknowledge again in a moment");
  }
  if (!a.done())
    return DeviceResult::failed(DeviceStatus::ProtectiveStop, "unlock refused: " + a.reply);
  log(LogLevel::Info, "arm: protective stop unlocked on the operator's acknowledgement");
  return DeviceResult::ok();
}

}  // namespace busboy
