#include "robot_station.h"

#include <stdexcept>

#include "common/log.h"
#include "kinematics/urdf_robot.h"
#include "realsense/realsense_camera.h"
#include "robotiq/robotiq_gripper.h"
#include "robotiq/robotiq_modbus_link.h"
#include "robotiq/robotiq_socket_link.h"
#include "simulated_station.h"
#include "ur/ur_arm.h"
#include "ur/ur_calibration.h"

namespace busboy {

RobotStation::RobotStation(RobotStationOptions options)
    : options_(std::move(options)),
      model_(stationModel(options_.cell)),
      noise_(options_.noise ? NoiseModel{} : NoiseModel::off()) {
  const UrConnectionOptions& c = options_.connection;
  connection_ = std::make_unique<UrConnection>(c);
  log(LogLevel::Info, "connecting to the UR controller at " + c.host);
  if (const NetResult r = connection_->connect(); !r.ok()) {
    throw std::runtime_error("cannot connect to the UR controller at " + c.host + ": " + r.message);
  }
  real_ = connection_->realRobot();
  UrdfRobot robot = loadCellRobot(options_.arm, {}, {});
  cli::placeRobot(robot, options_.cell);
  calibrated_ =
      std::make_unique<RobotModel>(calibratedModel(robot.model, *connection_->kinematics()));
  const CalibrationReport report =
      compareCalibration(robot.model, *calibrated_, *connection_->kinematics());
  calibration_ = report.summary;
  log(LogLevel::Info, calibration_);
  if (const DeviceResult up = connection_->bringUp(std::chrono::seconds(30)); !up) {
    throw std::runtime_error("the robot at " + c.host + " does not come up: " + up.message);
  }
  arm_ = std::make_unique<UrArm>(*connection_, *calibrated_);
  std::unique_ptr<RobotiqLink> link;
  if (options_.gripper_serial.empty()) {
    // A second per request: the URCap answers in milliseconds, a loaded machine can be slower.
    RobotiqSocketLinkOptions link_options;
    link_options.timeout = std::chrono::milliseconds(1000);
    auto socket = RobotiqSocketLink::connect(c.host, c.ports.gripper, link_options);
    if (!socket.result) {
      throw std::runtime_error("cannot reach the gripper on " + c.host + ":" +
                               std::to_string(c.ports.gripper) + ": " + socket.result.message);
    }
    link = std::move(socket.link);
  } else {
    auto serial = RobotiqModbusLink::open(options_.gripper_serial);
    if (!serial.result) {
      throw std::runtime_error("cannot open the gripper's serial line " + options_.gripper_serial +
                               ": " + serial.result.message);
    }
    link = std::move(serial.link);
  }
  gripper_ = std::make_unique<RobotiqGripper>(std::move(link));
  if (const DeviceResult a = gripper_->activate(); !a)
    throw std::runtime_error("the gripper does not activate: " + a.message);
  motion_ = std::make_shared<CellMotion>(*calibrated_, model_.cell);
  CameraRigOptions rig;
  rig.arm = options_.arm;
  rig.noise = options_.noise;
  rig.intrinsics = options_.cell.file.intrinsics;
  rig.camera_to_table = options_.cell.file.camera_to_table;
  rig_ = std::make_unique<CameraRig>(rig, model_.cell);
  if (options_.realsense) {
    RealsenseOptions camera;
    camera.serial = *options_.realsense;
    camera.camera_to_table = options_.cell.file.camera_to_table;
    Result<std::shared_ptr<Camera>> opened = openRealsenseCamera(camera);
    if (!opened) throw std::runtime_error("cannot open the RealSense camera: " + opened.reason);
    camera_ = *opened;
  }
  models_ = std::make_unique<KinematicTimeModels>(motion_);
  log(LogLevel::Info, "connected: " + name());
}

RobotStation::~RobotStation() = default;

std::string RobotStation::name() const {
  return std::string(real_ ? "UR controller" : "emulated UR controller") + " at " +
         options_.connection.host + " (" + connection_->controllerVersion() + "), Robotiq 2F-85 (" +
         gripper_->link().describe() +
         (camera_ ? "); table on the live RealSense D455" : "); table on the twin's D455");
}

std::unique_ptr<RunSession> RobotStation::open(const RunRequest& request) {
  return openTwinSession(
      request, model_, motion_, timeModel(request.bin_delay_s), *rig_, noise_, 0.0,
      SessionDevices{arm_.get(), gripper_.get(), camera_,
                     options_.record_dir.empty() ? std::filesystem::path()
                                                 : newRecordingFolder(options_.record_dir)});
}

std::optional<Sighting> RobotStation::look(const TableState& scene) {
  return lookThroughRig(*rig_, model_.cell, scene, ++looks_);
}

std::shared_ptr<const TimeModel> RobotStation::timeModel(double bin_delay_s) const {
  return models_->get(bin_delay_s);
}

Result<RgbdFrame> RobotStation::boardFrame() {
  if (camera_) {
    RgbdFrame frame;
    if (const DeviceResult r = camera_->capture(frame, std::chrono::milliseconds(2000)); !r) {
      return Result<RgbdFrame>::refused("the RealSense gave no frame: " + r.message);
    }
    return Result<RgbdFrame>::success(std::move(frame));
  }
  return Result<RgbdFrame>::refused(
      "this station sees the table through the twin's D455, not a real camera: "
      "a real board cannot be seen (not available on this station yet)");
}

Result<Eigen::Vector3d> RobotStation::touchPoint(const Eigen::Vector3d&) {
  const ArmState state = arm_->state();
  if (state.status != DeviceStatus::Ok) {
    return Result<Eigen::Vector3d>::refused("the arm is " + std::string(toString(state.status)) +
                                            ": its TCP cannot be read");
  }
  if (state.moving)
    return Result<Eigen::Vector3d>::refused(
        "the arm is moving: record the point once it rests on it");
  // The TCP as the controller computes it: its calibrated kinematics of the measured joints.
  return Result<Eigen::Vector3d>::success(calibrated_->baseInTable().inverse() *
                                          toolPose(*calibrated_, state.joints).translation());
}

}  // namespace busboy
