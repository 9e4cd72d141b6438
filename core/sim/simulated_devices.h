// The simulated cell's arm and gripper: they execute commands kinematically (the arm follows
// movej and movel exactly as planned, the fingers reach the commanded opening) in simulated time
// on a shared clock. A batch evaluation runs them as fast as possible (a move takes no real
// time); the console paces them to real time, in control periods, so a move can be watched,
// paused and stopped half-way. Faults can be injected to rehearse the operator's side of them.
// No OpenGL here: the twin (twin/) only draws what these report.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "common/result.h"
#include "devices/devices.h"
#include "kinematics/moves.h"
#include "kinematics/robot_model.h"

namespace busboy {

// Simulated seconds since the cell started. Thread-safe.
class SimulatedClock {
 public:
  // real_time_factor 0 runs as fast as possible; 1 sleeps one second for every simulated one.
  explicit SimulatedClock(double real_time_factor = 0.0);
  SimulatedClock(const SimulatedClock&) = delete;
  SimulatedClock& operator=(const SimulatedClock&) = delete;
  SimulatedClock(SimulatedClock&&) = delete;
  SimulatedClock& operator=(SimulatedClock&&) = delete;
  ~SimulatedClock() = default;

  void advance(double seconds);
  double now() const { return now_.load(); }
  bool paced() const { return factor_ > 0.0; }

 private:
  double factor_;
  std::atomic<double> now_{0.0};
};

// The UR controller's cycle: a paced move advances, and can be stopped, in these steps.
inline constexpr double kSimulatedControlPeriod = 0.008;  // s (125 Hz, a CB3's)

class SimulatedArm final : public Arm {
 public:
  // limits: the moves' defaults, each command's a and v replace those of its kind;
  // checkpoint_spacing: how densely movel checks the line (m), as the plan was checked.
  SimulatedArm(RobotModel model, const JointVector& start, std::shared_ptr<SimulatedClock> clock,
               MotionLimits limits = {}, double checkpoint_spacing = 0.005);

  ArmState state() const override;
  DeviceResult moveJoints(const JointVector& target, double acceleration, double speed,
                          std::stop_token stop) override;
  DeviceResult moveLinear(const Eigen::Isometry3d& target, double acceleration, double speed,
                          std::stop_token stop) override;
  DeviceResult stop() override;
  DeviceResult setSpeedFraction(double fraction) override;
  DeviceResult resetFault() override;

  // The arm goes into `status` (a protective stop, an emergency stop, a lost connection) once it
  // has moved for `after_s` more simulated seconds: a move running then stops there. 0: at once.
  void injectFault(DeviceStatus status, double after_s = 0.0);
  // An emergency stop stays until released (resetFault fails until then).
  void releaseEmergencyStop();

 private:
  struct Fault {
    DeviceStatus status = DeviceStatus::Ok;
    std::optional<double> at;  // simulated time it strikes; nullopt: struck already
  };
  template <typename Move>
  DeviceResult follow(const Move& move, std::stop_token stop);
  DeviceResult refusal() const;
  JointVector currentJoints() const;  // when a fault has struck, what every command returns

  RobotModel model_;
  std::shared_ptr<SimulatedClock> clock_;
  MotionLimits limits_;
  double spacing_;
  mutable std::mutex mutex_;  // guards what state() reads
  JointVector joints_;
  bool moving_ = false;
  double fraction_ = 1.0;
  Fault fault_;
  bool estop_pressed_ = false;
  std::atomic<unsigned> stops_{0};  // stop() calls: a move ends when this changes
};

class SimulatedGripper final : public Gripper {
 public:
  SimulatedGripper(double stroke, double settle_s, std::shared_ptr<SimulatedClock> clock);

  DeviceResult activate() override;
  DeviceResult moveTo(double width, double speed, double force, FingerWait wait,
                      std::stop_token stop) override;
  GripperState state() const override;
  DeviceResult stop() override;
  DeviceResult resetFault() override;

  // What the fingers meet when they close, set by the simulated world before each action: true,
  // the item the plan closes onto is there (the fingers stop on it); false, nothing is (they close
  // to the commanded width and hold nothing).
  void setSomethingToGrasp(bool present);
  void injectFault(std::string message);

 private:
  double stroke_;
  double settle_;
  std::shared_ptr<SimulatedClock> clock_;
  mutable std::mutex mutex_;
  double width_;
  GripperObjectStatus object_ = GripperObjectStatus::AtPosition;
  bool active_ = false;
  bool something_to_grasp_ = true;
  std::string fault_;
  std::atomic<unsigned> stops_{0};
};

}  // namespace busboy
