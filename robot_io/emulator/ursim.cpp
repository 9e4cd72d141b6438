#include "emulator/ursim.h"

#include <charconv>
#include <sstream>

#include "common/log.h"
#include "emulator/dashboard_server.h"
#include "emulator/emulated_gripper.h"
#include "emulator/gripper_modbus_pty.h"
#include "emulator/gripper_socket_server.h"
#include "emulator/primary_server.h"
#include "emulator/rtde_server.h"
#include "urscript/move_script.h"

namespace busboy {
namespace {

std::array<double, 6> vector6(const JointVector& v) {
  std::array<double, 6> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

std::array<double, 6> poseVector(const Eigen::Isometry3d& pose) {
  const Eigen::AngleAxisd r(pose.rotation());
  const Eigen::Vector3d rv = r.axis() * r.angle();
  return {pose.translation().x(),
          pose.translation().y(),
          pose.translation().z(),
          rv.x(),
          rv.y(),
          rv.z()};
}

RtdeValue output(const ControllerSnapshot& s, const std::string& name) {
  if (name == "timestamp") return s.time;
  if (name == "actual_q") return vector6(s.q);
  if (name == "actual_qd") return vector6(s.qd);
  if (name == "target_q") return vector6(s.target_q);
  if (name == "actual_TCP_pose" || name == "target_TCP_pose") return poseVector(s.tcp_in_base);
  if (name == "robot_mode") return static_cast<std::int32_t>(s.robot_mode);
  if (name == "safety_mode" || name == "safety_status")
    return static_cast<std::int32_t>(s.safety_mode);
  if (name == "runtime_state") return s.runtime_state;
  if (name == "speed_scaling") return s.robot_mode == UrRobotMode::Running ? 1.0 : 0.0;
  if (name == "target_speed_fraction") return s.speed_slider;
  if (name == "robot_status_bits") {
    return static_cast<std::uint32_t>((s.robot_mode != UrRobotMode::PowerOff ? 1u : 0u) |
                                      (s.program_running ? 2u : 0u));
  }
  if (name == "safety_status_bits") {
    return static_cast<std::uint32_t>((s.safety_mode == UrSafetyMode::Normal ? 1u : 0u) |
                                      (s.safety_mode == UrSafetyMode::ProtectiveStop ? 4u : 0u));
  }
  constexpr std::string_view kIntRegister = "output_int_register_";
  if (name.rfind(kIntRegister, 0) == 0) {
    int n = -1;
    std::from_chars(name.data() + kIntRegister.size(), name.data() + name.size(), n);
    if (n >= 0 && n < 48) return s.int_registers[static_cast<std::size_t>(n)];
  }
  return std::int32_t{0};  // the server sends the field's default for what is not modelled
}

std::optional<double> numberAfter(std::istringstream& in) {
  double v;
  if (in >> v) return v;
  return std::nullopt;
}

constexpr const char* kHelp =
    "busboy: commands: protective_stop | protective_stop_move N [AFTER_S] | emergency_stop | "
    "release_emergency_stop | stop_program | drop_connection | gripper_fault [CODE] | empty_grasps N | "
    "latency MS";

}  // namespace

Ursim::Ursim(UrsimOptions options) : options_(std::move(options)) {
  controller_ = std::make_unique<EmulatedController>(options_.controller);
  gripper_ =
      std::make_unique<EmulatedGripper>(EmulatedGripper::Options{options_.controller.time_scale});
  const bool e_series = options_.controller.arm == "ur5e";
  const RtdeGetUrControlVersionReply version = e_series ? RtdeGetUrControlVersionReply{5, 12, 2, 0}
                                                        : RtdeGetUrControlVersionReply{3, 15, 8, 0};
  // The rate a real controller of that generation streams at: a CB3's 125 Hz, an e-Series' 500 Hz.
  const double max_frequency = e_series ? 500.0 : 125.0;
  rtde_ = std::make_unique<RtdeServer>(
      RtdeServer::Options{options_.ports.rtde, options_.address, version, max_frequency},
      [this](const std::vector<std::string>& names) {
        const ControllerSnapshot now = controller_->snapshot();
        std::vector<RtdeValue> values;
        values.reserve(names.size());
        for (const std::string& name : names) values.push_back(output(now, name));
        return values;
      },
      [this](const RtdeDataPackage& in) {
        const auto& names = in.recipe().names();
        if (std::find(names.begin(), names.end(), "speed_slider_fraction") != names.end() &&
            std::find(names.begin(), names.end(), "speed_slider_mask") != names.end() &&
            in.getUInt32("speed_slider_mask") == 1) {
          controller_->setSpeedSlider(in.getDouble("speed_slider_fraction"));
        }
      });
  const auto snapshot = [this] {
    PrimarySnapshot s;
    s.mode = controller_->modeData();
    s.joints = controller_->jointData();
    s.kinematics = controller_->kinematics();
    return s;
  };
  VersionMessage v;
  v.major = static_cast<std::uint8_t>(version.major);
  v.minor = static_cast<std::uint8_t>(version.minor);
  v.bugfix = static_cast<std::int32_t>(version.bugfix);
  v.build = static_cast<std::int32_t>(version.build);
  v.build_date = "busboy-ursim";
  const auto run = [this](const std::string& program) { controller_->runProgram(program); };
  primary_ = std::make_unique<PrimaryServer>(
      PrimaryServer::Options{options_.ports.primary, options_.address, v}, snapshot, run);
  // The controller's messages go to the secondary interface, which busboy's driver reads.
  secondary_ = std::make_unique<PrimaryServer>(
      PrimaryServer::Options{options_.ports.secondary, options_.address, v},
      [this, snapshot] {
        PrimarySnapshot s = snapshot();
        s.messages = controller_->takeMessages();
        return s;
      },
      run);
  dashboard_ = std::make_unique<DashboardServer>(
      DashboardServer::Options{options_.ports.dashboard, options_.address},
      DashboardCallbacks{
          [this] { return controller_->dashboardView(); },
          [this](const DashboardRequest& r) { return controller_->dashboardAction(r); },
          [this](std::string_view line) { return command(line); }});
  gripper_socket_ = std::make_unique<GripperSocketServer>(
      *gripper_, GripperSocketServer::Options{options_.ports.gripper, options_.address});
  if (options_.modbus_pty) modbus_ = std::make_unique<GripperModbusPty>(*gripper_);
  if (options_.faults.protective_stop_move > 0) {
    controller_->protectiveStopDuringMove(options_.faults.protective_stop_move,
                                          options_.faults.protective_stop_after);
  }
  setLatency(options_.faults.latency);
  scheduler_ = std::jthread([this](const std::stop_token& stop) { schedule(stop); });
}

Ursim::~Ursim() {
  scheduler_.request_stop();
  if (scheduler_.joinable()) scheduler_.join();
}

UrPorts Ursim::ports() const {
  UrPorts p;
  p.rtde = rtde_->port();
  p.primary = primary_->port();
  p.secondary = secondary_->port();
  p.dashboard = dashboard_->port();
  p.gripper = gripper_socket_->port();
  return p;
}

std::string Ursim::modbusPath() const { return modbus_ ? modbus_->slavePath() : std::string(); }

std::string Ursim::describe() const {
  const UrPorts p = ports();
  std::string s = "RTDE " + options_.address + ":" + std::to_string(p.rtde) + ", primary " +
                  std::to_string(p.primary) + ", secondary " + std::to_string(p.secondary) +
                  ", dashboard " + std::to_string(p.dashboard) + ", gripper " +
                  std::to_string(p.gripper);
  if (modbus_) s += ", Modbus RTU on " + modbus_->slavePath();
  return s;
}

void Ursim::dropConnections() {
  rtde_->dropClient();
  primary_->dropClient();
  secondary_->dropClient();
}

void Ursim::setLatency(std::chrono::milliseconds latency) {
  primary_->addedLatency(latency);
  secondary_->addedLatency(latency);
  dashboard_->addedLatency(latency);
  gripper_socket_->addedLatency(latency);
}

void Ursim::schedule(const std::stop_token& stop) {
  // The timed faults as (simulated time, command), each run once.
  std::vector<std::pair<double, std::string>> timed;
  const UrsimFaults& f = options_.faults;
  if (f.protective_stop_at) timed.emplace_back(*f.protective_stop_at, "busboy protective_stop");
  if (f.emergency_stop_at) timed.emplace_back(*f.emergency_stop_at, "busboy emergency_stop");
  if (f.drop_connection_at) timed.emplace_back(*f.drop_connection_at, "busboy drop_connection");
  if (f.gripper_fault_at)
    timed.emplace_back(*f.gripper_fault_at,
                       "busboy gripper_fault " + std::to_string(f.gripper_fault));
  while (!stop.stop_requested() && !timed.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const double now = controller_->snapshot().time;
    for (auto it = timed.begin(); it != timed.end();) {
      if (now >= it->first) {
        (void)command(it->second);
        it = timed.erase(it);
      } else {
        ++it;
      }
    }
  }
}

std::optional<std::string> Ursim::command(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::string prefix, verb;
  in >> prefix >> verb;
  if (prefix != "busboy") return std::nullopt;
  std::string reply;
  if (verb == "protective_stop") {
    controller_->protectiveStop();
    reply = "protective stop";
  } else if (verb == "protective_stop_move") {
    const int n = static_cast<int>(numberAfter(in).value_or(1));
    const double after = numberAfter(in).value_or(0.3);
    controller_->protectiveStopDuringMove(n, after);
    reply = "protective stop during move " + std::to_string(n) + " from now, " +
            std::to_string(after) + " s into it";
  } else if (verb == "emergency_stop") {
    controller_->emergencyStop();
    reply = "emergency stop pressed";
  } else if (verb == "release_emergency_stop") {
    controller_->releaseEmergencyStop();
    reply = "emergency stop released";
  } else if (verb == "stop_program") {
    controller_->stopProgramFromPendant();
    reply = "program stopped from the pendant";
  } else if (verb == "drop_connection") {
    dropConnections();
    reply = "RTDE and primary connections dropped";
  } else if (verb == "gripper_fault") {
    const auto code = static_cast<std::uint8_t>(numberAfter(in).value_or(0x0E));
    gripper_->injectFault(code);
    reply = "gripper fault " + std::to_string(code);
  } else if (verb == "empty_grasps") {
    const int n = static_cast<int>(numberAfter(in).value_or(1));
    gripper_->emptyNextGrasps(n);
    reply = "the next " + std::to_string(n) + " grasps meet nothing";
  } else if (verb == "latency") {
    const auto ms = std::chrono::milliseconds(static_cast<long>(numberAfter(in).value_or(0)));
    setLatency(ms);
    reply = "latency " + std::to_string(ms.count()) + " ms";
  } else {
    return std::string(kHelp) + "\n";
  }
  log(LogLevel::Info, "ursim: " + reply);
  return "busboy: " + reply + "\n";
}

}  // namespace busboy
