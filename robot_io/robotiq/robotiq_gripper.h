// The Robotiq 2F-85 as busboy's Gripper (core/devices/devices.h), over either transport
// (robotiq_link.h). Openings in m map onto position counts by a RobotiqCalibration (the nominal
// ends 3 and 230 until calibrate() measures this gripper); speeds in m/s and forces in N onto
// rSP / rFR by robotiqSpeedCount / robotiqForceCount.
//
// A real 2F-85 reports an object (gOBJ 2) only when the fingers stop short of the requested
// position, so a grasp (a close that waits until the fingers stop, to an opening above 1 mm) asks
// for `squeeze` less than the opening the caller gave (the item's width), at most half of it, so
// a grasp of a thin wall is never a request to shut the fingers.
//
// Threading: the contract of devices.h. A command runs on one thread; state() and stop() may be
// called from any other meanwhile (the link serializes the requests, a mutex guards the newest
// status).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "devices/devices.h"
#include "robotiq/robotiq_calibration.h"
#include "robotiq/robotiq_link.h"

namespace busboy {

struct RobotiqGripperOptions {
  std::chrono::milliseconds poll_period{10};           // between status reads while waiting
  std::chrono::milliseconds activation_timeout{5000};  // reset plus activation
  std::chrono::milliseconds motion_timeout{5000};      // one move until the fingers stop
  double squeeze = 0.004;                              // m, asked beyond the item's opening
};

// What calibrate() gives: the calibration when result is Ok.
struct RobotiqCalibrationResult {
  DeviceResult result;
  std::optional<RobotiqCalibration> calibration;
};

class RobotiqGripper final : public Gripper {
 public:
  // `link` must not be null (std::invalid_argument otherwise).
  explicit RobotiqGripper(std::unique_ptr<RobotiqLink> link, RobotiqGripperOptions options = {},
                          RobotiqCalibration calibration = RobotiqCalibration::nominal());
  RobotiqGripper(const RobotiqGripper&) = delete;
  RobotiqGripper& operator=(const RobotiqGripper&) = delete;
  RobotiqGripper(RobotiqGripper&&) = delete;
  RobotiqGripper& operator=(RobotiqGripper&&) = delete;
  ~RobotiqGripper() override = default;

  // Reset (rACT 0, until STA 0) then activate (rACT 1, until STA 3); Timeout after
  // activation_timeout, Fault when the gripper reports one.
  DeviceResult activate() override;
  // width m in [0, stroke], speed m/s and force N in the 2F-85's ranges (InvalidCommand naming
  // the value otherwise). UntilStopped: Ok once the fingers stopped (state().holding() tells a
  // grasp), Cancelled on the stop token or stop(), Timeout after motion_timeout. Return: Ok once
  // the gripper accepted the request.
  DeviceResult moveTo(double width, double speed, double force, FingerWait wait,
                      std::stop_token stop) override;
  // Reads the gripper; on a failed read the newest state known, with the failure's status.
  GripperState state() const override;
  // rGTO 0: the fingers hold where they are; a running moveTo ends with Cancelled.
  DeviceResult stop() override;
  // Reset and activate again: rACT 0 -> 1 clears the gripper's fault (manual, gFLT). An active
  // gripper without a fault is left alone (re-activating would drop what it holds).
  DeviceResult resetFault() override;

  // Opens fully, closes fully on nothing, and measures both ends (RobotiqCalibration::fromStatus);
  // on success the calibration is kept and used from then on. Fault naming the end when the
  // fingers met something or did not travel.
  RobotiqCalibrationResult calibrate();
  RobotiqCalibration calibration() const;
  const RobotiqLink& link() const { return *link_; }

 private:
  // The status read now (kept as the newest), or the link's failure.
  DeviceResult readStatus(RobotiqStatus& status) const;
  DeviceResult send(const RobotiqActionRequest& request);
  // Polls until the status satisfies `done`, a fault, the deadline, or a stop (stop() since
  // `generation`, or `stop` requested): then holds the fingers and returns Cancelled.
  template <typename Done>
  DeviceResult pollUntil(Done done, std::chrono::milliseconds timeout, const char* what,
                         const std::stop_token& stop, std::uint64_t generation);
  DeviceResult moveToCount(std::uint8_t count, std::uint8_t speed, std::uint8_t force,
                           FingerWait wait, const std::stop_token& stop, std::uint64_t generation);
  std::string where() const;  // "Robotiq gripper (socket 127.0.0.1:63352)"

  const std::unique_ptr<RobotiqLink> link_;
  const RobotiqGripperOptions options_;
  mutable std::mutex mutex_;  // guards the members below
  RobotiqCalibration calibration_;
  mutable std::optional<RobotiqStatus> newest_;  // the newest status read
  mutable DeviceClock::time_point newest_stamp_{};
  RobotiqActionRequest last_request_;              // what stop() holds with
  std::atomic<std::uint64_t> stop_generation_{0};  // counts stop() calls
};

}  // namespace busboy
