#include "primary/primary_packages.h"

#include <bit>

namespace busboy {
namespace {

constexpr std::uint8_t kModeData = 0, kJointData = 1, kKinematicsInfo = 5;

void f32(ByteWriter& w, float v) { w.u32(std::bit_cast<std::uint32_t>(v)); }
float f32(ByteReader& r, const char* field) { return std::bit_cast<float>(r.u32(field)); }

// Starts a package or sub-package whose 4-byte size is patched in when it ends.
std::size_t begin(ByteWriter& w, std::uint8_t type) {
  const std::size_t at = w.size();
  w.u32(0);
  w.u8(type);
  return at;
}

void end(ByteWriter& w, std::size_t at) {
  const auto size = static_cast<std::uint32_t>(w.size() - at);
  w.patchU16(at, static_cast<std::uint16_t>(size >> 16));
  w.patchU16(at + 2, static_cast<std::uint16_t>(size));
}

void six(ByteWriter& w, const std::array<double, 6>& v) {
  for (double x : v) w.f64(x);
}
std::array<double, 6> six(ByteReader& r, const char* field) {
  std::array<double, 6> v{};
  for (double& x : v) x = r.f64(field);
  return v;
}

// Reads the package header: checks the size against the bytes and the type.
ByteReader open(const Bytes& package, std::uint8_t type, const char* what) {
  ByteReader r(package, what);
  const std::uint32_t size = r.u32("size");
  if (size != package.size())
    r.fail("size field " + std::to_string(size) + " but " + std::to_string(package.size()) +
           " bytes");
  const std::uint8_t t = r.u8("type");
  if (t != type) r.fail("type " + std::to_string(t) + ", expected " + std::to_string(type));
  return r;
}

// Opens a ROBOT_MESSAGE that must be of message type `type`, reading its timestamp and source.
ByteReader openMessage(const Bytes& package, std::uint8_t type, const char* what,
                       std::uint64_t& timestamp, std::int8_t& source) {
  ByteReader r = open(package, kPrimaryRobotMessage, what);
  timestamp = r.u64("timestamp");
  source = static_cast<std::int8_t>(r.u8("source"));
  if (const std::uint8_t t = r.u8("message type"); t != type) {
    r.fail("message type " + std::to_string(t) + ", expected " + std::to_string(type));
  }
  return r;
}

void messageHeader(ByteWriter& w, std::uint64_t timestamp, std::int8_t source, std::uint8_t type) {
  w.u64(timestamp);
  w.u8(static_cast<std::uint8_t>(source));
  w.u8(type);
}

}  // namespace

Bytes serializeRobotState(const RobotModeData* mode, const JointData* joints,
                          const KinematicsInfo* kinematics) {
  ByteWriter w;
  const std::size_t package = begin(w, kPrimaryRobotState);
  if (mode) {
    const std::size_t sub = begin(w, kModeData);
    w.u64(mode->timestamp);
    for (bool b : {mode->real_robot_connected, mode->real_robot_enabled, mode->robot_power_on,
                   mode->emergency_stopped, mode->protective_stopped, mode->program_running,
                   mode->program_paused}) {
      w.u8(b ? 1 : 0);
    }
    w.u8(static_cast<std::uint8_t>(mode->robot_mode));
    w.u8(mode->control_mode);
    w.f64(mode->target_speed_fraction);
    w.f64(mode->speed_scaling);
    w.f64(mode->target_speed_fraction_limit);
    w.u8(0);  // reserved
    end(w, sub);
  }
  if (joints) {
    const std::size_t sub = begin(w, kJointData);
    for (const JointState& j : *joints) {
      w.f64(j.q_actual);
      w.f64(j.q_target);
      w.f64(j.qd_actual);
      f32(w, j.current);
      f32(w, j.voltage);
      f32(w, j.motor_temperature);
      f32(w, j.micro_temperature);
      w.u8(j.joint_mode);
    }
    end(w, sub);
  }
  if (kinematics) {
    const std::size_t sub = begin(w, kKinematicsInfo);
    for (std::uint32_t c : kinematics->checksum) w.u32(c);
    six(w, kinematics->dh_theta);
    six(w, kinematics->dh_a);
    six(w, kinematics->dh_d);
    six(w, kinematics->dh_alpha);
    w.u32(kinematics->calibration_status);
    end(w, sub);
  }
  end(w, package);
  return w.take();
}

RobotState parseRobotState(const Bytes& package) {
  ByteReader r = open(package, kPrimaryRobotState, "primary robot state");
  RobotState state;
  while (r.left() > 0) {
    const std::size_t start = r.offset();
    const std::uint32_t size = r.u32("sub-package size");
    const std::uint8_t subtype = r.u8("sub-package type");
    if (size < 5 || start + size > package.size()) {
      r.fail("sub-package " + std::to_string(subtype) + " of size " + std::to_string(size) +
             " does not fit");
    }
    const Bytes body(package.begin() + static_cast<std::ptrdiff_t>(start),
                     package.begin() + static_cast<std::ptrdiff_t>(start + size));
    ByteReader s(body, "primary sub-package " + std::to_string(subtype));
    s.u32("size");
    s.u8("type");
    if (subtype == kModeData) {
      RobotModeData m;
      m.timestamp = s.u64("timestamp");
      bool* flags[] = {&m.real_robot_connected, &m.real_robot_enabled, &m.robot_power_on,
                       &m.emergency_stopped,    &m.protective_stopped, &m.program_running,
                       &m.program_paused};
      for (bool* f : flags) *f = s.u8("flag") != 0;
      m.robot_mode = static_cast<std::int8_t>(s.u8("robot_mode"));
      m.control_mode = s.u8("control_mode");
      m.target_speed_fraction = s.f64("target_speed_fraction");
      m.speed_scaling = s.f64("speed_scaling");
      m.target_speed_fraction_limit = s.f64("target_speed_fraction_limit");
      s.u8("reserved");
      s.expectEnd();
      state.mode = m;
    } else if (subtype == kJointData) {
      JointData joints{};
      for (JointState& j : joints) {
        j.q_actual = s.f64("q_actual");
        j.q_target = s.f64("q_target");
        j.qd_actual = s.f64("qd_actual");
        j.current = f32(s, "current");
        j.voltage = f32(s, "voltage");
        j.motor_temperature = f32(s, "motor_temperature");
        j.micro_temperature = f32(s, "micro_temperature");
        j.joint_mode = s.u8("joint_mode");
      }
      s.expectEnd();
      state.joints = joints;
    } else if (subtype == kKinematicsInfo) {
      KinematicsInfo k;
      for (std::uint32_t& c : k.checksum) c = s.u32("checksum");
      k.dh_theta = six(s, "dh_theta");
      k.dh_a = six(s, "dh_a");
      k.dh_d = six(s, "dh_d");
      k.dh_alpha = six(s, "dh_alpha");
      k.calibration_status = s.u32("calibration_status");
      s.expectEnd();
      state.kinematics = k;
    } else {
      ++state.skipped;
    }
    r.text(size - 5, "sub-package body");  // past it, whatever it was
  }
  return state;
}

std::uint8_t robotMessageType(const Bytes& package) {
  ByteReader r = open(package, kPrimaryRobotMessage, "primary robot message");
  r.u64("timestamp");
  r.u8("source");
  return r.u8("message type");
}

Bytes serializeVersion(const VersionMessage& m) {
  ByteWriter w;
  const std::size_t package = begin(w, kPrimaryRobotMessage);
  messageHeader(w, m.timestamp, m.source, kPrimaryVersionMessage);
  w.u8(static_cast<std::uint8_t>(m.project.size()));
  w.text(m.project);
  w.u8(m.major);
  w.u8(m.minor);
  w.i32(m.bugfix);
  w.i32(m.build);
  w.text(m.build_date);
  end(w, package);
  return w.take();
}

VersionMessage parseVersion(const Bytes& package) {
  VersionMessage m;
  ByteReader r = openMessage(package, kPrimaryVersionMessage, "primary version message",
                             m.timestamp, m.source);
  m.project = r.text(r.u8("project name length"), "project name");
  m.major = r.u8("major");
  m.minor = r.u8("minor");
  m.bugfix = r.i32("bugfix");
  m.build = r.i32("build");
  m.build_date = r.rest("build date");
  return m;
}

Bytes serializeKey(const KeyMessage& m) {
  ByteWriter w;
  const std::size_t package = begin(w, kPrimaryRobotMessage);
  messageHeader(w, m.timestamp, m.source, kPrimaryKeyMessage);
  w.i32(m.code);
  w.i32(m.argument);
  w.u8(static_cast<std::uint8_t>(m.title.size()));
  w.text(m.title);
  w.text(m.text);
  end(w, package);
  return w.take();
}

KeyMessage parseKey(const Bytes& package) {
  KeyMessage m;
  ByteReader r =
      openMessage(package, kPrimaryKeyMessage, "primary key message", m.timestamp, m.source);
  m.code = r.i32("code");
  m.argument = r.i32("argument");
  m.title = r.text(r.u8("title length"), "title");
  m.text = r.rest("text");
  return m;
}

std::optional<Bytes> PrimaryStream::next() {
  if (buffer_.size() < 5) return std::nullopt;
  ByteReader r(buffer_, "primary stream");
  const std::uint32_t size = r.u32("size");
  if (size < 5 || size > max_size_) {
    throw ProtocolError("primary stream: a package of " + std::to_string(size) +
                        " bytes (accepted: 5 to " + std::to_string(max_size_) +
                        "); the stream is out of step");
  }
  if (buffer_.size() < size) return std::nullopt;
  Bytes package(buffer_.begin(), buffer_.begin() + size);
  buffer_.erase(buffer_.begin(), buffer_.begin() + size);
  return package;
}

}  // namespace busboy
