// The console's station on a UR controller (a real UR5 with its Robotiq 2F-85, or busboy-ursim):
// the arm driver over RTDE, the secondary interface and the dashboard, the gripper over the
// URCap's socket, and the twin's camera and outcome simulator for the table (until the real
// camera and cell arrive), which follows the actions the devices actually carried out. The
// kinematics the planner and executor use are the robot's own calibration, read on connect.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "camera_rig.h"
#include "cli/cell_option.h"
#include "devices/devices.h"
#include "execution/cell_motion.h"
#include "kinematics/robot_model.h"
#include "sim/noise_model.h"
#include "station.h"
#include "ur/ur_connection.h"

namespace busboy {

class UrArm;
class RobotiqGripper;

struct RobotStationOptions {
  UrConnectionOptions connection;
  std::string arm = "ur5";  // the nominal model the calibration corrects
  // The gripper over Modbus RTU on this serial device (a USB-RS485 adapter, "/dev/ttyUSB0");
  // empty: over the URCap's socket on the controller.
  std::string gripper_serial;
  bool noise = true;                 // the twin table's outcome and camera noise
  std::filesystem::path record_dir;  // each run's frames recorded here (newRecordingFolder)
  // The cell (--cell): its sizes, and with a file the arm's base and tool offset before the
  // controller's calibration corrects the joints; `arm` names the arm.
  cli::ToolCell cell;
  // The live D455 through librealsense2 (--camera realsense[:SERIAL]), posed by the cell file;
  // nullopt: the table is seen through the twin's D455. "" takes the first camera found.
  std::optional<std::string> realsense;
};

class RobotStation final : public Station {
 public:
  // Connects, reads the calibration, powers the robot on and releases its brakes when needed,
  // activates the gripper. Throws std::runtime_error saying what failed (which port, which
  // device), so the console can say it and stay up.
  explicit RobotStation(RobotStationOptions options);
  RobotStation(const RobotStation&) = delete;
  RobotStation& operator=(const RobotStation&) = delete;
  RobotStation(RobotStation&&) = delete;
  RobotStation& operator=(RobotStation&&) = delete;
  ~RobotStation() override;

  std::string name() const override;
  bool simulated() const override { return !real_; }
  const PlanningModel& model() const override { return model_; }
  std::unique_ptr<RunSession> open(const RunRequest& request) override;
  std::optional<Sighting> look(const TableState& scene) override;
  std::shared_ptr<const TimeModel> timeModel(double bin_delay_s) const override;
  // The calibration dock's. The table is on the twin's D455 here, which cannot see a real board:
  // boardFrame() is refused until a real camera is wired. touchPoint() reads the arm's measured
  // joints (where the operator jogged the TCP) through the controller's own kinematics.
  CellFile cellFile() const override { return options_.cell.file; }
  Result<RgbdFrame> boardFrame() override;
  Result<Eigen::Vector3d> touchPoint(const Eigen::Vector3d& point_in_table) override;

 private:
  RobotStationOptions options_;
  const PlanningModel& model_;
  std::unique_ptr<UrConnection> connection_;
  std::unique_ptr<RobotModel> calibrated_;
  std::unique_ptr<UrArm> arm_;
  std::unique_ptr<RobotiqGripper> gripper_;
  std::shared_ptr<const CellMotion> motion_;
  std::shared_ptr<Camera> camera_;  // the live D455, when one is used
  std::unique_ptr<CameraRig> rig_;
  NoiseModel noise_;
  bool real_ = true;
  std::string calibration_;
  std::unique_ptr<class KinematicTimeModels> models_;
  std::uint64_t looks_ = 0;
};

}  // namespace busboy
