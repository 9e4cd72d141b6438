// busboy-ursim's emulator: one emulated UR controller (emulated_controller.h) with a Robotiq
// 2F-85 on its tool (emulated_gripper.h), behind the ports a real controller has: RTDE (30004),
// primary and secondary (30001, 30002), dashboard (29999), the URCap's gripper socket (63352) and
// optionally a pseudo-terminal answering Modbus RTU as the gripper does. Everything binds
// 127.0.0.1 unless told otherwise; a port of 0 takes a free one (tests).
//
// Faults are injected from the options (at a time, or during the Nth move) or at any moment by
// the dashboard's extra commands ("busboy protective_stop", "busboy help" lists them).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "emulator/emulated_controller.h"
#include "ur/ur_connection.h"

namespace busboy {

class EmulatedGripper;
class RtdeServer;
class PrimaryServer;
class DashboardServer;
class GripperSocketServer;
class GripperModbusPty;

struct UrsimFaults {
  std::optional<double> protective_stop_at;  // simulated s since start
  int protective_stop_move = 0;              // during this move (1: the first); 0: none
  double protective_stop_after = 0.3;        // simulated s into that move
  std::optional<double> emergency_stop_at;
  std::optional<double> drop_connection_at;  // RTDE and the primary interfaces close
  std::optional<double> gripper_fault_at;
  std::uint8_t gripper_fault = 0x0E;     // over-current
  std::chrono::milliseconds latency{0};  // added before every reply and state package
};

struct UrsimOptions {
  std::string address = "127.0.0.1";
  UrPorts ports;  // 0: a free one
  EmulatedControllerOptions controller;
  bool modbus_pty = false;
  UrsimFaults faults;
};

class Ursim {
 public:
  // Binds every port; throws std::runtime_error naming the one it could not bind.
  explicit Ursim(UrsimOptions options);
  Ursim(const Ursim&) = delete;
  Ursim& operator=(const Ursim&) = delete;
  Ursim(Ursim&&) = delete;
  Ursim& operator=(Ursim&&) = delete;
  ~Ursim();

  // The ports as bound.
  UrPorts ports() const;
  std::string modbusPath() const;  // empty without the pseudo-terminal
  EmulatedController& controller() { return *controller_; }
  EmulatedGripper& gripper() { return *gripper_; }
  const RtdeServer& rtde() const { return *rtde_; }

  // One fault-injection command (the dashboard's "busboy ..." lines); the reply line, or
  // nullopt when `line` is not one.
  std::optional<std::string> command(std::string_view line);
  // Closes RTDE's and the primary interfaces' clients at once, as a pulled cable does.
  void dropConnections();
  void setLatency(std::chrono::milliseconds latency);
  // "rtde 127.0.0.1:30004, primary 30001, ..." for the log.
  std::string describe() const;

 private:
  void schedule(const std::stop_token& stop);

  UrsimOptions options_;
  std::unique_ptr<EmulatedController> controller_;
  std::unique_ptr<EmulatedGripper> gripper_;
  std::unique_ptr<RtdeServer> rtde_;
  std::unique_ptr<PrimaryServer> primary_;
  std::unique_ptr<PrimaryServer> secondary_;
  std::unique_ptr<DashboardServer> dashboard_;
  std::unique_ptr<GripperSocketServer> gripper_socket_;
  std::unique_ptr<GripperModbusPty> modbus_;
  std::jthread scheduler_;
};

}  // namespace busboy
