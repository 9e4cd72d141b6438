// The Robotiq URCap's socket protocol (port 63352 on the robot, ASCII; digest 6.1, ur_rtde
// robotiq_gripper.cpp, RQPY robotiq_gripper.py). Requests are lines: "SET <VAR> <int> [<VAR>
// <int> ...]\n" answered by exactly "ack" (no line break: both clients compare the whole receive
// buffer), and "GET <VAR>\n" answered by "<VAR> <int>\n". Values are device counts 0..255
// (position 0 = open), flags 0/1; no units. Client and server side, no sockets.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "byte_io.h"

namespace busboy {

enum class RobotiqVariable {
  Act,  // activation request, 0/1
  Gto,  // go to the requested position, 0/1
  Atr,  // automatic release, 0/1
  Ard,  // automatic release direction, 0/1 (polarity unverified)
  Pos,  // requested position on SET, actual position on GET, 0..255
  Spe,  // speed, 0..255
  For,  // force, 0..255
  Sta,  // activation status 0..3 (read only)
  Pre,  // echo of the requested position 0..255 (read only)
  Obj,  // object detection 0..3 (read only)
  Flt,  // fault code 0..15 (read only)
};

// "ACT", "POS"; nullopt for a name the URCap does not have.
std::string_view socketName(RobotiqVariable variable);
std::optional<RobotiqVariable> variableFromSocketName(std::string_view name);
bool isWritable(RobotiqVariable variable);
// The largest value the variable takes (1 for flags, 3 for STA and OBJ, 15 for FLT, else 255).
int maxValue(RobotiqVariable variable);

struct RobotiqSetting {
  RobotiqVariable variable = RobotiqVariable::Pos;
  int value = 0;
  bool operator==(const RobotiqSetting&) const = default;
};

// The reply to every accepted SET.
inline constexpr std::string_view kRobotiqAck = "ack";

// ---- client side ----------------------------------------------------------------------------

// "SET POS 128 SPE 255 FOR 150 GTO 1\n": in the order given. Throws std::invalid_argument for
// no settings, a read-only variable or a value out of its range, naming it.
std::string formatSet(std::span<const RobotiqSetting> settings);
// "GET POS\n"
std::string formatGet(RobotiqVariable variable);
// Throws ProtocolError unless the reply is "ack" (one trailing line break tolerated); the
// message names the request and the reply.
void parseAck(std::string_view request, std::string_view reply);
// "POS 123" (with or without its '\n') -> 123. Throws ProtocolError for another variable's
// name, a missing, non-numeric or out-of-range value, or anything after it.
int parseGetReply(RobotiqVariable variable, std::string_view reply);

// ---- server side (the emulator) -------------------------------------------------------------

struct RobotiqSocketRequest {
  enum class Kind { Set, Get };
  Kind kind = Kind::Get;
  std::vector<RobotiqSetting> settings;             // Set: in the order sent
  RobotiqVariable variable = RobotiqVariable::Sta;  // Get
};

// One request line, with or without its '\n'. Throws ProtocolError naming the line and what is
// wrong: an unknown verb or variable, a read-only variable in SET, a value out of range.
RobotiqSocketRequest parseSocketRequest(std::string_view line);
// "POS 123\n". Throws std::invalid_argument for a value out of the variable's range.
std::string formatGetReply(RobotiqVariable variable, int value);

}  // namespace busboy
