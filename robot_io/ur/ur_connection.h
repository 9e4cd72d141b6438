// The links to one UR controller: RTDE (30004) for the arm's state at the controller's rate and
// the speed slider, the secondary interface (30002) for the URScript programs and the robot
// state's modes and kinematic calibration, and the dashboard server (29999) for power, brakes
// and unlocking a protective stop. Connected on request only, never again by itself: a lost
// link stays lost until reconnect() is asked for (the operator's Acknowledge).
//
// Threading: connect(), reconnect() and disconnect() from one thread at a time; the rest from
// any thread, also while a reconnect replaces the links (a lock shared by the readers and held
// alone by the reconnect; latest() never waits for it, so the GUI's state reads never block).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <vector>

#include "dashboard/dashboard_modes.h"
#include "devices/devices.h"
#include "net/tcp.h"
#include "primary/primary_packages.h"

namespace busboy {

class RtdeClient;
class RtdeDataPackage;
class PrimaryClient;
class DashboardClient;

struct UrPorts {
  std::uint16_t rtde = 30004;
  std::uint16_t primary = 30001;
  std::uint16_t secondary = 30002;
  std::uint16_t dashboard = 29999;
  std::uint16_t gripper = 63352;  // the Robotiq URCap's socket
};

struct UrConnectionOptions {
  std::string host = "127.0.0.1";  // configured, never discovered
  UrPorts ports;
  std::chrono::milliseconds timeout{2000};  // connecting and each reply
  double rtde_frequency = 0.0;              // Hz; 0: the controller's rate
  // RTDE's watchdog: lost after 5 periods without data, but never sooner than this. Generous,
  // because a console rendering the twin on a 2-core machine can starve a loopback emulator
  // for a tenth of a second; a real cable pulled is seen within it all the same.
  std::chrono::milliseconds watchdog_floor{400};
};

// The RTDE outputs the arm driver reads, and its inputs.
const std::vector<std::string>& urArmOutputs();
const std::vector<std::string>& urArmInputs();

class UrConnection {
 public:
  explicit UrConnection(UrConnectionOptions options);
  UrConnection(const UrConnection&) = delete;
  UrConnection& operator=(const UrConnection&) = delete;
  UrConnection(UrConnection&&) = delete;
  UrConnection& operator=(UrConnection&&) = delete;
  ~UrConnection();

  const UrConnectionOptions& options() const { return options_; }
  // All three links, and the first robot state (with the calibration) within the timeout.
  NetResult connect();
  void disconnect();
  // After a lost link, on the operator's request: the links again, from scratch.
  NetResult reconnect();
  bool connected() const;
  // A link lost (RTDE's watchdog, a closed socket); the reason names which.
  bool lost() const;
  std::string lostReason() const;

  // RTDE's newest data package and when it came; nullopt before the first, when not connected,
  // or while a reconnect is under way.
  struct Sample {
    std::shared_ptr<const RtdeDataPackage> package;
    std::chrono::steady_clock::time_point at;
  };
  std::optional<Sample> latest() const;
  // The speed slider over RTDE's inputs, (0, 1].
  NetResult setSpeedSlider(double fraction);
  NetResult sendScript(const std::string& program);
  // The controller's messages since the last call (runtime exceptions, program started and
  // stopped), also written to the log.
  std::vector<KeyMessage> takeMessages();

  // From the secondary interface's robot state.
  std::optional<KinematicsInfo> kinematics() const;
  std::optional<RobotModeData> modeData() const;
  // The controller says it drives a real arm (not URSim, not busboy's emulator).
  bool realRobot() const;
  std::string controllerVersion() const;  // "5.12.2.0"

  // Power on and release the brakes when the robot is not running yet; waits (within `timeout`)
  // until it runs. Fails with the reason (an emergency stop pressed, no answer).
  DeviceResult bringUp(std::chrono::milliseconds timeout);
  // Only on the operator's Acknowledge: closes the safety popup and unlocks the protective stop.
  // The controller refuses within 5 s of the stop; the message then says to try again.
  DeviceResult unlockProtectiveStop();

 private:
  NetResult connectAll();
  void disconnectLocked();

  UrConnectionOptions options_;
  mutable std::shared_mutex links_;  // guards the three pointers below
  std::unique_ptr<RtdeClient> rtde_;
  std::unique_ptr<PrimaryClient> secondary_;
  std::unique_ptr<DashboardClient> dashboard_;
  mutable std::mutex mutex_;
  bool connected_ = false;
};

}  // namespace busboy
