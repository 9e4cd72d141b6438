// The arm side of busboy's UR controller emulator: a UR5 (or UR5e) with a deliberately perturbed
// kinematic calibration, moved by the core's kinematics and move profiles (sim/simulated_devices.h)
// in real time (or scaled), a servo loop at the controller's rate that samples it, the robot and
// safety modes as a controller reports them, the URScript subset busboy sends
// (urscript_program.h) run on a program thread of its own, the output integer registers, the
// speed slider, the dashboard's actions, and injected faults. No sockets: the emulator's servers
// (ursim.h) read and command it.
//
// Frames and units: joints in rad; poses in the robot's base frame as URScript takes them
// (m, axis-angle rad); times in simulated seconds since the controller started.
// Threading: every public method is safe from any thread.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "dashboard/dashboard_protocol.h"
#include "kinematics/robot_model.h"
#include "primary/primary_packages.h"
#include "sim/simulated_devices.h"

namespace busboy {

// How long the emulated controller takes to power on and to release the brakes, and how long
// after a protective stop it refuses the unlock (the dashboard's 5 s rule), simulated s.
inline constexpr double kEmulatedPowerOnSeconds = 0.5;
inline constexpr double kEmulatedBrakeReleaseSeconds = 0.5;
inline constexpr double kProtectiveStopUnlockDelay = 5.0;

struct EmulatedControllerOptions {
  std::string arm = "ur5";        // "ur5" (CB3 geometry) or "ur5e"
  double time_scale = 1.0;        // simulated seconds per wall second (> 0)
  double control_period = 0.002;  // the servo loop's period, simulated s (500 Hz, an e-Series)
  bool powered = false;           // start powered on with the brakes released
  bool real_robot = false;        // what robot mode data's real_robot_connected says
  bool perturb_calibration = true;
};

// The nominal DH parameters with the emulator's calibration offsets on d and a (each below a
// millimetre, as a factory calibration's are). The twists stay nominal, so the closed-form
// inverse kinematics stays exact for the emulated robot.
UrParameters perturbedCalibration(const UrParameters& nominal);

// One sample of the servo loop.
struct ControllerSnapshot {
  double time = 0.0;  // s
  JointVector q{};    // rad
  JointVector qd{};   // rad/s
  JointVector target_q{};
  Eigen::Isometry3d tcp_in_base = Eigen::Isometry3d::Identity();  // the active TCP
  UrRobotMode robot_mode = UrRobotMode::PowerOff;
  UrSafetyMode safety_mode = UrSafetyMode::Normal;
  std::uint32_t runtime_state = 1;  // RTDE: 1 stopped, 2 playing
  double speed_slider = 1.0;
  bool program_running = false;
  std::array<std::int32_t, 48> int_registers{};
};

class EmulatedController {
 public:
  // Throws std::invalid_argument for an unknown arm or a time scale that is not positive.
  explicit EmulatedController(EmulatedControllerOptions options = {});
  EmulatedController(const EmulatedController&) = delete;
  EmulatedController& operator=(const EmulatedController&) = delete;
  EmulatedController(EmulatedController&&) = delete;
  EmulatedController& operator=(EmulatedController&&) = delete;
  ~EmulatedController();

  const EmulatedControllerOptions& options() const { return options_; }
  // The emulated robot as it truly is (its perturbed calibration), base at the origin.
  const RobotModel& robot() const { return robot_; }
  ControllerSnapshot snapshot() const;

  // A URScript program from the primary or secondary interface: replaces the running one (which
  // stops first, as the controller does). One that does not compile, or calls what this
  // controller does not run, does not start: a runtime exception message says why.
  void runProgram(const std::string& text);
  void setSpeedSlider(double fraction);  // (0, 1]; others are ignored, as the controller does

  // The primary interface's view.
  RobotModeData modeData() const;
  JointData jointData() const;
  KinematicsInfo kinematics() const;
  std::vector<KeyMessage> takeMessages();

  // The dashboard server's view and actions.
  DashboardView dashboardView() const;
  DashboardOutcome dashboardAction(const DashboardRequest& request);

  // Faults, as a pendant, a collision or a button would cause them.
  void protectiveStop();
  // The `n`th move from now (1: the next) stops `after_s` simulated seconds into its motion.
  void protectiveStopDuringMove(int n, double after_s);
  void emergencyStop();
  void releaseEmergencyStop();
  void stopProgramFromPendant();
  int movesStarted() const { return moves_started_.load(); }

 private:
  void servo(std::stop_token stop);
  void execute(const struct ScriptProgram& program, std::stop_token stop);
  // Runs one call; false ends the program (a fault, a stop, a runtime exception).
  bool call(const struct ScriptCall& c, std::stop_token stop);
  void runtimeException(const std::string& program, const std::string& text);
  void message(const std::string& title, const std::string& text);
  void endProgram();
  double now() const;
  bool readyToMove(std::string& why) const;

  EmulatedControllerOptions options_;
  RobotModel robot_;  // base at the origin: URScript poses are in the base frame
  std::shared_ptr<SimulatedClock> motion_clock_;
  std::unique_ptr<SimulatedArm> arm_;
  std::chrono::steady_clock::time_point started_;

  mutable std::mutex mutex_;
  ControllerSnapshot snapshot_;
  Eigen::Isometry3d tcp_ = Eigen::Isometry3d::Identity();  // flange to the active TCP
  std::optional<double> powering_at_;                      // when power on completes
  std::optional<double> releasing_at_;                     // when the brake release completes
  std::optional<double> protective_since_;
  bool estop_pressed_ = false;
  std::string program_name_;
  std::vector<KeyMessage> messages_;
  int stop_move_ = 0;  // protectiveStopDuringMove's countdown
  double stop_after_s_ = 0.0;

  std::mutex program_mutex_;  // one program thread at a time
  std::jthread program_;
  std::atomic<int> moves_started_{0};
  std::jthread servo_;
};

}  // namespace busboy
