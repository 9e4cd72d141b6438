#include "emulator/emulated_controller.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "emulator/urscript_program.h"
#include "execution/cell_motion.h"
#include "kinematics/inverse_kinematics.h"
#include "model/cell_parameters.h"

namespace busboy {
namespace {

const std::set<std::string>& knownFunctions() {
  static const std::set<std::string> names{
      "movej",   "movel", "stopj",   "stopl", "write_output_integer_register",
      "set_tcp", "sleep", "textmsg", "sync"};
  return names;
}

Eigen::Isometry3d poseFromList(const std::vector<double>& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  const Eigen::Vector3d rv(p[3], p[4], p[5]);
  if (rv.norm() > 1e-12)
    pose.linear() = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  return pose;
}

UrSafetyMode urSafety(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Normal: return UrSafetyMode::Normal;
    case SafetyMode::Reduced: return UrSafetyMode::Reduced;
    case SafetyMode::ProtectiveStop: return UrSafetyMode::ProtectiveStop;
    case SafetyMode::SafeguardStop: return UrSafetyMode::SafeguardStop;
    case SafetyMode::EmergencyStop: return UrSafetyMode::RobotEmergencyStop;
    case SafetyMode::Fault: return UrSafetyMode::Fault;
  }
  return UrSafetyMode::Fault;
}

RobotModel emulatedRobot(const EmulatedControllerOptions& o) {
  UrParameters p;
  if (o.arm == "ur5") {
    p = ur5Parameters();
  } else if (o.arm == "ur5e") {
    p = ur5eParameters();
  } else {
    throw std::invalid_argument("the emulator has no arm '" + o.arm + "' (it has ur5 and ur5e)");
  }
  if (o.perturb_calibration) p = perturbedCalibration(p);
  return RobotModel(p, Eigen::Isometry3d::Identity(), defaultCell().tcp_offset);
}

// The cell's home pose, where the arm waits (the cell's nominal robot; the base frame's joints
// are the same wherever the base stands).
JointVector homeJoints(const std::string& arm) {
  UrParameters p = arm == "ur5e" ? ur5eParameters() : ur5Parameters();
  CellParameters cell = defaultCell();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(cell.robot_base.x, cell.robot_base.y, 0.0);
  return CellMotion(RobotModel(p, base, cell.tcp_offset), cell).home();
}

}  // namespace

UrParameters perturbedCalibration(const UrParameters& nominal) {
  UrParameters p = nominal;
  // Offsets of the size a factory calibration finds (tenths of a millimetre to a millimetre).
  constexpr JointVector kDeltaD{0.00042, 0.0, 0.0, -0.00031, 0.00027, -0.00018};
  constexpr JointVector kDeltaA{0.0, 0.00085, -0.00064, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    p.d[i] += kDeltaD[i];
    p.a[i] += kDeltaA[i];
  }
  p.name = nominal.name + " (emulated calibration)";
  return p;
}

EmulatedController::EmulatedController(EmulatedControllerOptions options)
    : options_(std::move(options)), robot_(emulatedRobot(options_)) {
  if (!(options_.time_scale > 0.0))
    throw std::invalid_argument("the emulator's time scale must be positive");
  if (!(options_.control_period > 0.0))
    throw std::invalid_argument("the emulator's control period must be positive");
  motion_clock_ = std::make_shared<SimulatedClock>(1.0 / options_.time_scale);
  arm_ = std::make_unique<SimulatedArm>(robot_, homeJoints(options_.arm), motion_clock_);
  tcp_ = robot_.flangeToTool();
  started_ = std::chrono::steady_clock::now();
  snapshot_.q = snapshot_.target_q = homeJoints(options_.arm);
  snapshot_.tcp_in_base = toolPose(robot_, snapshot_.q);
  snapshot_.robot_mode = options_.powered ? UrRobotMode::Running : UrRobotMode::PowerOff;
  servo_ = std::jthread([this](std::stop_token stop) { servo(stop); });
}

EmulatedController::~EmulatedController() {
  {
    const std::lock_guard lock(program_mutex_);
    if (program_.joinable()) {
      program_.request_stop();
      (void)arm_->stop();
      program_.join();
    }
  }
  servo_.request_stop();
  if (servo_.joinable()) servo_.join();
}

double EmulatedController::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() *
         options_.time_scale;
}

ControllerSnapshot EmulatedController::snapshot() const {
  const std::lock_guard lock(mutex_);
  return snapshot_;
}

void EmulatedController::servo(std::stop_token stop) {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.control_period / options_.time_scale));
  auto next = std::chrono::steady_clock::now();
  while (!stop.stop_requested()) {
    next += period;
    std::this_thread::sleep_until(next);
    if (std::chrono::steady_clock::now() > next + 20 * period)
      next = std::chrono::steady_clock::now();
    // The arm is read under the lock, as the program's register writes read it (call()): a
    // sample can then never pair a move's "reached" register with joints read before it ended.
    const std::lock_guard lock(mutex_);
    const ArmState arm = arm_->state();
    const double t = now();
    const double dt = t - snapshot_.time;
    for (std::size_t i = 0; i < kArmJoints; ++i) {
      snapshot_.qd[i] = dt > 0.0 ? (arm.joints[i] - snapshot_.q[i]) / dt : 0.0;
    }
    snapshot_.time = t;
    snapshot_.q = arm.joints;
    // The active TCP's pose: the model's tool frame moved to the TCP the program set.
    snapshot_.tcp_in_base = flangePose(robot_, arm.joints) * tcp_;
    snapshot_.speed_slider = arm.speed_fraction;
    const UrSafetyMode safety = urSafety(arm.safety_mode);
    if (safety == UrSafetyMode::ProtectiveStop &&
        snapshot_.safety_mode != UrSafetyMode::ProtectiveStop) {
      protective_since_ = t;
    }
    snapshot_.safety_mode = estop_pressed_ ? UrSafetyMode::RobotEmergencyStop : safety;
    if (powering_at_ && t >= *powering_at_) {
      powering_at_.reset();
      snapshot_.robot_mode = UrRobotMode::Idle;
    }
    if (releasing_at_ && t >= *releasing_at_) {
      releasing_at_.reset();
      if (snapshot_.robot_mode == UrRobotMode::Idle) snapshot_.robot_mode = UrRobotMode::Running;
    }
  }
}

void EmulatedController::setSpeedSlider(double fraction) {
  if (fraction > 0.0 && fraction <= 1.0) (void)arm_->setSpeedFraction(fraction);
}

void EmulatedController::message(const std::string& title, const std::string& text) {
  KeyMessage m;
  m.timestamp = static_cast<std::uint64_t>(now() * 1e6);
  m.source = -2;  // the controller
  m.title = title;
  m.text = text;
  messages_.push_back(std::move(m));
}

void EmulatedController::runtimeException(const std::string& program, const std::string& text) {
  const std::lock_guard lock(mutex_);
  message("RUNTIME_EXCEPTION", program + ": " + text);
}

void EmulatedController::runProgram(const std::string& text) {
  ScriptProgram program;
  try {
    program = parseScript(text);
    for (const ScriptCall& c : program.calls) {
      if (!knownFunctions().count(c.function)) {
        throw ScriptError(c.line, "compile error: name '" + c.function + "' is not defined");
      }
    }
  } catch (const ScriptError& e) {
    runtimeException(program.name.empty() ? "program" : program.name, e.what());
    return;
  }
  const std::lock_guard lock(program_mutex_);
  if (program_.joinable()) {
    program_.request_stop();
    (void)arm_->stop();
    program_.join();
  }
  {
    const std::lock_guard state(mutex_);
    program_name_ = program.name;
    snapshot_.runtime_state = 2;
    snapshot_.program_running = true;
    message("PROGRAM_XXX_STARTED", program.name);
  }
  program_ = std::jthread(
      [this, program = std::move(program)](std::stop_token stop) { execute(program, stop); });
}

void EmulatedController::execute(const ScriptProgram& program, std::stop_token stop) {
  for (const ScriptCall& c : program.calls) {
    if (stop.stop_requested() || !call(c, stop)) break;
  }
  endProgram();
}

void EmulatedController::endProgram() {
  const std::lock_guard lock(mutex_);
  snapshot_.runtime_state = 1;
  snapshot_.program_running = false;
  message("PROGRAM_XXX_STOPPED", program_name_);
}

bool EmulatedController::readyToMove(std::string& why) const {
  const std::lock_guard lock(mutex_);
  if (snapshot_.robot_mode != UrRobotMode::Running) {
    why = "the robot is " + std::string(dashboardName(snapshot_.robot_mode)) + ", not RUNNING";
    return false;
  }
  if (snapshot_.safety_mode != UrSafetyMode::Normal &&
      snapshot_.safety_mode != UrSafetyMode::Reduced) {
    why = "the robot is in " + std::string(dashboardName(snapshot_.safety_mode));
    return false;
  }
  return true;
}

bool EmulatedController::call(const ScriptCall& c, std::stop_token stop) {
  const auto number = [&](std::size_t index, const std::string& name, double fallback) {
    const ScriptValue* v = c.argument(index, name);
    return v && v->kind == ScriptValue::Kind::Number ? v->number : fallback;
  };
  const auto fail = [&](const std::string& why) {
    runtimeException(program_name_,
                     "line " + std::to_string(c.line) + ": " + c.function + ": " + why);
    return false;
  };
  if (c.function == "write_output_integer_register") {
    const int reg = static_cast<int>(number(0, "address", -1));
    if (reg < 0 || reg > 47) return fail("register " + std::to_string(reg) + " outside 0 to 47");
    const std::lock_guard lock(mutex_);
    snapshot_.int_registers[static_cast<std::size_t>(reg)] =
        static_cast<std::int32_t>(number(1, "value", 0));
    // A real controller writes the register in the control cycle the move ended in, whose sample
    // holds the final joints: so does this one, rather than the servo's last, older reading.
    // (Under load the servo's reading lagged, and the driver saw a move "reached" 1 mrad short.)
    const ArmState arm = arm_->state();
    snapshot_.q = arm.joints;
    snapshot_.tcp_in_base = flangePose(robot_, arm.joints) * tcp_;
    return true;
  }
  if (c.function == "set_tcp") {
    const ScriptValue* p = c.argument(0, "pose");
    if (!p || p->kind != ScriptValue::Kind::Pose) return fail("needs a pose p[...]");
    const std::lock_guard lock(mutex_);
    tcp_ = poseFromList(p->list);
    return true;
  }
  if (c.function == "stopj" || c.function == "stopl") {
    (void)arm_->stop();
    return true;
  }
  if (c.function == "textmsg") {
    const ScriptValue* v = c.argument(0, "s1");
    const std::lock_guard lock(mutex_);
    message("TEXTMSG", v && v->kind == ScriptValue::Kind::String
                           ? v->text
                           : std::to_string(v ? v->number : 0.0));
    return true;
  }
  if (c.function == "sleep" || c.function == "sync") {
    const double seconds = c.function == "sync" ? options_.control_period : number(0, "t", 0.0);
    const double until = now() + seconds;
    while (now() < until) {
      if (stop.stop_requested()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
  }
  // movej and movel
  const ScriptValue* target = c.argument(0, "q");
  if (!target ||
      (target->kind != ScriptValue::Kind::List && target->kind != ScriptValue::Kind::Pose)) {
    return fail("needs joint positions [...] or a pose p[...]");
  }
  if (target->kind == ScriptValue::Kind::List && target->list.size() != kArmJoints) {
    return fail("needs 6 joint positions, got " + std::to_string(target->list.size()));
  }
  std::string why;
  if (!readyToMove(why)) return fail(why);
  const bool joint_move = c.function == "movej";
  const double a = number(1, "a", joint_move ? 1.4 : 1.2);
  const double v = number(2, "v", joint_move ? 1.05 : 0.25);
  if (!(a > 0.0) || !(v > 0.0)) return fail("acceleration and speed must be positive");
  Eigen::Isometry3d tcp;
  {
    const std::lock_guard lock(mutex_);
    tcp = tcp_;
  }
  JointVector q{};
  std::optional<Eigen::Isometry3d> tool;  // the model's tool frame at the target
  if (target->kind == ScriptValue::Kind::Pose) {
    tool = poseFromList(target->list) * tcp.inverse() * robot_.flangeToTool();
  } else {
    for (std::size_t i = 0; i < kArmJoints; ++i) q[i] = target->list[i];
  }
  if (joint_move && tool) {
    const std::optional<JointVector> solved =
        nearestSolution(robot_, inverseKinematics(robot_, *tool), arm_->state().joints);
    if (!solved) return fail("no inverse kinematics solution for the pose");
    q = *solved;
    tool.reset();
  }
  if (!joint_move && !tool) tool = toolPose(robot_, q);
  {
    const std::lock_guard lock(mutex_);
    snapshot_.target_q = joint_move ? q : snapshot_.target_q;
    if (stop_move_ > 0 && --stop_move_ == 0)
      arm_->injectFault(DeviceStatus::ProtectiveStop, stop_after_s_);
  }
  ++moves_started_;
  const DeviceResult r =
      joint_move ? arm_->moveJoints(q, a, v, stop) : arm_->moveLinear(*tool, a, v, stop);
  if (r) return true;
  if (r.status == DeviceStatus::InvalidCommand) return fail(r.message);
  return false;  // stopped or faulted: the safety mode says which
}

}  // namespace busboy
