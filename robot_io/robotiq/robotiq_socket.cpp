#include "robotiq/robotiq_socket.h"

#include <array>
#include <charconv>
#include <stdexcept>
#include <utility>

namespace busboy {
namespace {

constexpr std::array<std::pair<RobotiqVariable, std::string_view>, 11> kNames{{
    {RobotiqVariable::Act, "ACT"},
    {RobotiqVariable::Gto, "GTO"},
    {RobotiqVariable::Atr, "ATR"},
    {RobotiqVariable::Ard, "ARD"},
    {RobotiqVariable::Pos, "POS"},
    {RobotiqVariable::Spe, "SPE"},
    {RobotiqVariable::For, "FOR"},
    {RobotiqVariable::Sta, "STA"},
    {RobotiqVariable::Pre, "PRE"},
    {RobotiqVariable::Obj, "OBJ"},
    {RobotiqVariable::Flt, "FLT"},
}};

std::string_view trimLineEnd(std::string_view s) {
  if (s.ends_with('\n')) s.remove_suffix(1);
  if (s.ends_with('\r')) s.remove_suffix(1);
  return s;
}

// Splits on single spaces; an empty word (two spaces, a leading space) stays, so it is refused.
std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto space = s.find(' ', start);
    out.push_back(s.substr(start, space == std::string_view::npos ? space : space - start));
    if (space == std::string_view::npos) return out;
    start = space + 1;
  }
}

std::optional<int> number(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

bool inRange(RobotiqVariable variable, int value) {
  return value >= 0 && value <= maxValue(variable);
}

std::string rangeText(RobotiqVariable variable) {
  return "0.." + std::to_string(maxValue(variable));
}

}  // namespace

std::string_view socketName(RobotiqVariable variable) {
  for (const auto& [v, name] : kNames) {
    if (v == variable) return name;
  }
  return "?";
}

std::optional<RobotiqVariable> variableFromSocketName(std::string_view name) {
  for (const auto& [v, n] : kNames) {
    if (n == name) return v;
  }
  return std::nullopt;
}

bool isWritable(RobotiqVariable variable) {
  switch (variable) {
    case RobotiqVariable::Sta:
    case RobotiqVariable::Pre:
    case RobotiqVariable::Obj:
    case RobotiqVariable::Flt: return false;
    default: return true;
  }
}

int maxValue(RobotiqVariable variable) {
  switch (variable) {
    case RobotiqVariable::Act:
    case RobotiqVariable::Gto:
    case RobotiqVariable::Atr:
    case RobotiqVariable::Ard: return 1;
    case RobotiqVariable::Sta:
    case RobotiqVariable::Obj: return 3;
    case RobotiqVariable::Flt: return 15;
    case RobotiqVariable::Pos:
    case RobotiqVariable::Spe:
    case RobotiqVariable::For:
    case RobotiqVariable::Pre: return 255;
  }
  return 0;
}

// ---- client side ----------------------------------------------------------------------------

std::string formatSet(std::span<const RobotiqSetting> settings) {
  if (settings.empty()) throw std::invalid_argument("Robotiq SET: no variable given");
  std::string out = "SET";
  for (const auto& s : settings) {
    const std::string name(socketName(s.variable));
    if (!isWritable(s.variable))
      throw std::invalid_argument("Robotiq SET " + name + ": the variable is read only");
    if (!inRange(s.variable, s.value)) {
      throw std::invalid_argument("Robotiq SET " + name + ": value " + std::to_string(s.value) +
                                  " is not " + rangeText(s.variable));
    }
    out += ' ' + name + ' ' + std::to_string(s.value);
  }
  return out + '\n';
}

std::string formatGet(RobotiqVariable variable) {
  return "GET " + std::string(socketName(variable)) + '\n';
}

void parseAck(std::string_view request, std::string_view reply) {
  if (trimLineEnd(reply) == kRobotiqAck) return;
  throw ProtocolError("Robotiq socket '" + std::string(trimLineEnd(request)) +
                      "': expected 'ack', got '" + std::string(reply) + "'");
}

int parseGetReply(RobotiqVariable variable, std::string_view reply) {
  const std::string name(socketName(variable));
  const auto refuse = [&](const std::string& why) {
    throw ProtocolError("Robotiq socket 'GET " + name + "': reply '" + std::string(reply) +
                        "': " + why);
  };
  const auto w = words(trimLineEnd(reply));
  if (w.size() != 2) refuse("expected '" + name + " <value>'");
  if (w[0] != name) refuse("names " + std::string(w[0]) + ", not " + name);
  const auto value = number(w[1]);
  if (!value) refuse("value '" + std::string(w[1]) + "' is not a number");
  if (!inRange(variable, *value))
    refuse("value " + std::to_string(*value) + " is not " + rangeText(variable));
  return *value;
}

// ---- server side ----------------------------------------------------------------------------

RobotiqSocketRequest parseSocketRequest(std::string_view request_line) {
  const auto text = trimLineEnd(request_line);
  const auto refuse = [&](const std::string& why) {
    throw ProtocolError("Robotiq socket request '" + std::string(text) + "': " + why);
  };
  const auto w = words(text);
  const auto variable = [&](std::string_view name) {
    const auto v = variableFromSocketName(name);
    if (!v) refuse("unknown variable '" + std::string(name) + "'");
    return *v;
  };
  RobotiqSocketRequest request;
  if (w[0] == "GET") {
    if (w.size() != 2) refuse("GET takes one variable");
    request.kind = RobotiqSocketRequest::Kind::Get;
    request.variable = variable(w[1]);
    return request;
  }
  if (w[0] != "SET") refuse("unknown verb '" + std::string(w[0]) + "'");
  if (w.size() < 3 || w.size() % 2 == 0) refuse("SET takes pairs of variable and value");
  request.kind = RobotiqSocketRequest::Kind::Set;
  for (std::size_t i = 1; i < w.size(); i += 2) {
    const auto v = variable(w[i]);
    if (!isWritable(v)) refuse(std::string(w[i]) + " is read only");
    const auto value = number(w[i + 1]);
    if (!value)
      refuse(std::string(w[i]) + " value '" + std::string(w[i + 1]) + "' is not a number");
    if (!inRange(v, *value))
      refuse(std::string(w[i]) + " value " + std::to_string(*value) + " is not " + rangeText(v));
    request.settings.push_back({v, *value});
  }
  return request;
}

std::string formatGetReply(RobotiqVariable variable, int value) {
  if (!inRange(variable, value)) {
    throw std::invalid_argument("Robotiq " + std::string(socketName(variable)) + " value " +
                                std::to_string(value) + " is not " + rangeText(variable));
  }
  return std::string(socketName(variable)) + ' ' + std::to_string(value) + '\n';
}

}  // namespace busboy
