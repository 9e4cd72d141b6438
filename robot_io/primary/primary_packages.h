// The primary/secondary interface's packages (ports 30001/30002) that busboy reads, and writes in
// its emulator: the robot state's mode, joint and kinematics sub-packages, and the version and
// key messages. Layouts per ur-robotiq-protocols.md section 4.1 (G-PRIM, URCL primary parser):
//
//   package      int32 size (the whole package, these 5 bytes included), uint8 type
//   ROBOT_STATE  (16) a sequence of sub-packages: uint32 size (incl. its 5 header bytes), uint8
//   subtype ROBOT_MESSAGE (20) uint64 timestamp, int8 source, uint8 message type, body
//
// All numbers big-endian. Parsing throws ProtocolError naming the package, field and offset;
// sub-packages and messages of kinds busboy does not read are skipped by their size.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "byte_io.h"

namespace busboy {

inline constexpr std::uint8_t kPrimaryRobotState = 16;
inline constexpr std::uint8_t kPrimaryRobotMessage = 20;
// Message types of a ROBOT_MESSAGE that busboy reads.
inline constexpr std::uint8_t kPrimaryVersionMessage = 3;
inline constexpr std::uint8_t kPrimaryKeyMessage = 7;

// Sub-package 0 (47 bytes since 3.5).
struct RobotModeData {
  std::uint64_t timestamp = 0;  // controller time, us
  bool real_robot_connected = false;
  bool real_robot_enabled = false;
  bool robot_power_on = false;
  bool emergency_stopped = false;
  bool protective_stopped = false;
  bool program_running = false;
  bool program_paused = false;
  std::int8_t robot_mode = 0;  // the controller's ROBOT_MODE_* number (ur-robotiq-protocols.md 2.7)
  std::uint8_t control_mode = 0;
  double target_speed_fraction = 0.0;  // the speed slider, 0..1
  double speed_scaling = 0.0;
  double target_speed_fraction_limit = 0.0;
  friend bool operator==(const RobotModeData&, const RobotModeData&) = default;
};

// Sub-package 1: per joint, base to wrist 3.
struct JointState {
  double q_actual = 0.0;           // rad
  double q_target = 0.0;           // rad
  double qd_actual = 0.0;          // rad/s
  float current = 0.0f;            // A
  float voltage = 0.0f;            // V
  float motor_temperature = 0.0f;  // deg C
  float micro_temperature = 0.0f;  // deg C
  std::uint8_t joint_mode = 0;
  friend bool operator==(const JointState&, const JointState&) = default;
};
using JointData = std::array<JointState, 6>;

// Sub-package 5: the robot's own kinematic calibration, the DH parameters it was measured with
// (m, rad), and a checksum per joint that changes when it is recalibrated.
struct KinematicsInfo {
  std::array<std::uint32_t, 6> checksum{};
  std::array<double, 6> dh_theta{}, dh_a{}, dh_d{}, dh_alpha{};
  std::uint32_t calibration_status = 0;
  friend bool operator==(const KinematicsInfo&, const KinematicsInfo&) = default;
};

// What one ROBOT_STATE package held of what busboy reads.
struct RobotState {
  std::optional<RobotModeData> mode;
  std::optional<JointData> joints;
  std::optional<KinematicsInfo> kinematics;
  int skipped = 0;  // sub-packages of other kinds
};

// Message 3: sent on connect.
struct VersionMessage {
  std::uint64_t timestamp = 0;
  std::int8_t source = 0;
  std::string project = "URControl";
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  std::int32_t bugfix = 0;
  std::int32_t build = 0;
  std::string build_date;
  friend bool operator==(const VersionMessage&, const VersionMessage&) = default;
};

// Message 7: PROGRAM_XXX_STARTED / PROGRAM_XXX_STOPPED with the program's name, and the like.
struct KeyMessage {
  std::uint64_t timestamp = 0;
  std::int8_t source = 0;
  std::int32_t code = 0;
  std::int32_t argument = 0;
  std::string title;
  std::string text;
  friend bool operator==(const KeyMessage&, const KeyMessage&) = default;
};

// Whole packages, header included.
Bytes serializeRobotState(const RobotModeData* mode, const JointData* joints,
                          const KinematicsInfo* kinematics);
RobotState parseRobotState(const Bytes& package);
Bytes serializeVersion(const VersionMessage& m);
Bytes serializeKey(const KeyMessage& m);
// The message type of a ROBOT_MESSAGE package (3 version, 7 key, ...).
std::uint8_t robotMessageType(const Bytes& package);
VersionMessage parseVersion(const Bytes& package);
KeyMessage parseKey(const Bytes& package);

// Splits a byte stream into whole packages; refuses a size below 5 or above `max_size`.
class PrimaryStream {
 public:
  explicit PrimaryStream(std::size_t max_size = 1 << 16) : max_size_(max_size) {}
  void feed(const Bytes& bytes) { buffer_.insert(buffer_.end(), bytes.begin(), bytes.end()); }
  // The next whole package, or nullopt until more bytes come.
  std::optional<Bytes> next();

 private:
  std::size_t max_size_;
  Bytes buffer_;
};

}  // namespace busboy
