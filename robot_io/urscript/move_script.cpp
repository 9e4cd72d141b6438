#include "urscript/move_script.h"

#include <charconv>
#include <cmath>

namespace busboy {
namespace {

void checkFinite(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw std::invalid_argument(what + " is " + std::to_string(v) + ", not a finite number");
}

void checkProfile(const MoveProfile& p, const char* move) {
  checkFinite(p.acceleration, std::string(move) + " acceleration");
  checkFinite(p.speed, std::string(move) + " speed");
  if (p.acceleration <= 0.0 || p.speed <= 0.0) {
    throw std::invalid_argument(std::string(move) + ": acceleration " +
                                scriptNumber(p.acceleration) + " and speed " +
                                scriptNumber(p.speed) + " must both be positive");
  }
}

void checkId(std::int32_t id) {
  if (id < 1) throw std::invalid_argument("move id " + std::to_string(id) + ": ids start at 1");
}

std::string list(const double* v, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i > 0 ? ", " : "") + scriptNumber(v[i]);
  return out + "]";
}

std::string program(std::int32_t id, const std::string& motion, const std::string& prelude = {}) {
  const std::string n = std::to_string(id);
  return "def busboy_move_" + n + "():\n" + prelude + "  write_output_integer_register(" +
         std::to_string(kMoveStartedRegister) + ", " + n + ")\n" + "  " + motion + "\n" +
         "  write_output_integer_register(" + std::to_string(kMoveReachedRegister) + ", " + n +
         ")\n" + "end\n";
}

}  // namespace

std::string scriptNumber(double value) {
  if (value == 0.0) return "0";  // also -0
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, value);
  return std::string(text, r.ptr);
}

std::string movejProgram(std::int32_t id, const JointVector& q, const MoveProfile& profile) {
  checkId(id);
  for (std::size_t i = 0; i < q.size(); ++i)
    checkFinite(q[i], "movej joint " + std::to_string(i + 1));
  checkProfile(profile, "movej");
  return program(id, "movej(" + list(q.data(), static_cast<int>(q.size())) +
                         ", a=" + scriptNumber(profile.acceleration) +
                         ", v=" + scriptNumber(profile.speed) + ")");
}

namespace {

// "p[x, y, z, rx, ry, rz]" of a pose, each value checked finite.
std::string poseText(const Eigen::Isometry3d& pose, const char* what) {
  const Eigen::AngleAxisd rotation(pose.rotation());
  const Eigen::Vector3d rv = rotation.axis() * rotation.angle();
  const double values[6] = {pose.translation().x(),
                            pose.translation().y(),
                            pose.translation().z(),
                            rv.x(),
                            rv.y(),
                            rv.z()};
  for (int i = 0; i < 6; ++i)
    checkFinite(values[i], std::string(what) + " value " + std::to_string(i + 1));
  return "p" + list(values, 6);
}

std::string movel(const Eigen::Isometry3d& tool_pose, const MoveProfile& profile) {
  const std::string pose = poseText(tool_pose, "movel pose");
  checkProfile(profile, "movel");
  return "movel(" + pose + ", a=" + scriptNumber(profile.acceleration) +
         ", v=" + scriptNumber(profile.speed) + ")";
}

}  // namespace

std::string movelProgram(std::int32_t id, const Eigen::Isometry3d& tool_pose,
                         const MoveProfile& profile) {
  checkId(id);
  return program(id, movel(tool_pose, profile));
}

std::string movelProgram(std::int32_t id, const Eigen::Isometry3d& tool_pose,
                         const MoveProfile& profile, const Eigen::Isometry3d& flange_to_tcp) {
  checkId(id);
  const std::string tcp = "  set_tcp(" + poseText(flange_to_tcp, "TCP") + ")\n";
  return program(id, movel(tool_pose, profile), tcp);
}

std::string stopProgram(double deceleration) {
  checkFinite(deceleration, "stopj deceleration");
  if (deceleration <= 0.0)
    throw std::invalid_argument("stopj deceleration " + scriptNumber(deceleration) +
                                " must be positive");
  return "def busboy_stop():\n  stopj(" + scriptNumber(deceleration) + ")\nend\n";
}

}  // namespace busboy
