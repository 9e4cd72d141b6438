// The Robotiq 2F-85 as busboy's emulator plays it: takes action requests (the three action
// registers, robotiq_modbus.h) and reports the status at any time; the URCap socket server
// (gripper_socket_server.h) and the Modbus pseudo-terminal (gripper_modbus_pty.h) put it on
// the wire. No sockets here.
//
// Its time is a steady clock scaled by `time_scale` (simulated seconds per wall second), so a
// test can run a 4 s move in 4 ms without changing what happens. Activation takes 0.5 s (STA 1,
// then 3). The fingers travel at the speed the rSP count means (robotiq_calibration.h) between
// the nominal ends, count 3 open and 230 closed on nothing. The emulator's world: a close to a
// count short of fully closed (below 225) meets an item right there and stops on it (gOBJ 2); a
// close to 225 or beyond meets nothing (gOBJ 3); an opening ends with gOBJ 3 (until activated
// gOBJ reads 0, as in the manual's examples). A motion asked for
// without rACT sets fault 0x07, before the activation finished 0x05 (both clear with the next
// valid request); an injected fault stops the fingers until a reset (rACT 0, then 1).
//
// Threading: every method is safe from any thread (one mutex).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>

#include "robotiq/robotiq_modbus.h"
#include "robotiq/robotiq_status.h"

namespace busboy {

class EmulatedGripper {
 public:
  struct Options {
    double time_scale = 1.0;  // simulated s per wall s, > 0
  };
  // The open end, the closed end on nothing, the count below which a close meets an item.
  static constexpr int kOpenCount = 3;
  static constexpr int kClosedCount = 230;
  static constexpr int kItemLimitCount = 228;
  static constexpr double kActivationTime = 0.5;  // simulated s

  // Throws std::invalid_argument naming a time_scale that is not > 0.
  explicit EmulatedGripper(Options options);
  EmulatedGripper() : EmulatedGripper(Options{}) {}
  EmulatedGripper(const EmulatedGripper&) = delete;
  EmulatedGripper& operator=(const EmulatedGripper&) = delete;
  EmulatedGripper(EmulatedGripper&&) = delete;
  EmulatedGripper& operator=(EmulatedGripper&&) = delete;
  ~EmulatedGripper() = default;

  // The three action registers written (all fields at once, as a Modbus write or one SET does).
  void request(const RobotiqActionRequest& request);
  RobotiqActionRequest lastRequest() const;
  RobotiqStatus status() const;

  // Fault injection. A fault code 0x01..0x0F (std::invalid_argument otherwise): the fingers stop
  // where they are and gFLT reads the code until a reset.
  void injectFault(std::uint8_t code);
  // The next `n` closes meet nothing: they go to the requested count and end with gOBJ 3.
  void emptyNextGrasps(int n);

  // Action requests taken and status reports given.
  std::uint64_t requestsServed() const { return requests_.load(); }
  std::uint64_t statusReads() const { return reads_.load(); }

 private:
  struct Motion {
    double from = 0;   // counts
    double to = 0;     // counts: where the fingers stop
    double start = 0;  // simulated s
    double rate = 0;   // counts per simulated s
    GripperObjectStatus outcome = GripperObjectStatus::AtPosition;
  };
  double now() const;  // simulated s since construction
  double positionAt(double t) const;
  GripperObjectStatus objectAt(double t) const;
  RobotiqActivation activationAt(double t) const;
  void holdAt(double t);  // ends a motion where the fingers are
  void startMotion(double t);

  const Options options_;
  const std::chrono::steady_clock::time_point epoch_;
  mutable std::mutex mutex_;
  RobotiqActionRequest request_;
  std::optional<double> activation_start_;  // simulated s of rACT 0 -> 1
  bool motion_accepted_ = false;            // the current rGTO 1 request has been acted on
  std::optional<Motion> motion_;
  double position_ = kOpenCount;                                  // counts, while no motion runs
  GripperObjectStatus object_ = GripperObjectStatus::AtPosition;  // while no motion runs
  std::uint8_t fault_ = 0;
  int empty_grasps_ = 0;
  mutable std::atomic<std::uint64_t> requests_{0};
  mutable std::atomic<std::uint64_t> reads_{0};
};

}  // namespace busboy
