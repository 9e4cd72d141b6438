#include "robotiq/robotiq_socket_link.h"

#include <algorithm>
#include <vector>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;

DeviceStatus deviceStatusOf(NetStatus status, bool connecting) {
  switch (status) {
    case NetStatus::Ok: return DeviceStatus::Ok;
    case NetStatus::Timeout: return connecting ? DeviceStatus::NotConnected : DeviceStatus::Timeout;
    case NetStatus::Refused: return DeviceStatus::NotConnected;
    case NetStatus::Closed:
    case NetStatus::Error: break;
  }
  return connecting ? DeviceStatus::NotConnected : DeviceStatus::ConnectionLost;
}

std::string quoted(const std::string& line) {
  std::string s = line;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return "'" + s + "'";
}

}  // namespace

RobotiqSocketLinkConnected RobotiqSocketLink::connect(const std::string& host, std::uint16_t port,
                                                      RobotiqSocketLinkOptions options) {
  Connected c = TcpConnection::connect(host, port, options.timeout);
  if (!c.result.ok()) {
    return {DeviceResult::failed(deviceStatusOf(c.result.status, true),
                                 "Robotiq socket " + host + ":" + std::to_string(port) +
                                     ": cannot connect: " + c.result.message),
            nullptr};
  }
  return {DeviceResult::ok(), std::unique_ptr<RobotiqSocketLink>(new RobotiqSocketLink(
                                  host, port, options, std::move(c.connection)))};
}

RobotiqSocketLink::RobotiqSocketLink(std::string host, std::uint16_t port,
                                     RobotiqSocketLinkOptions options, TcpConnection connection)
    : host_(std::move(host)), port_(port), options_(options), connection_(std::move(connection)) {}

std::string RobotiqSocketLink::describe() const {
  return "socket " + host_ + ":" + std::to_string(port_);
}

DeviceResult RobotiqSocketLink::fail(DeviceStatus status, const std::string& why) {
  connection_.close();
  received_.clear();
  return DeviceResult::failed(status, "Robotiq " + describe() + ": " + why);
}

DeviceResult RobotiqSocketLink::ensureConnected() {
  if (connection_.isOpen()) return DeviceResult::ok();
  Connected c = TcpConnection::connect(host_, port_, options_.timeout);
  if (!c.result.ok()) {
    return fail(deviceStatusOf(c.result.status, true), "cannot reconnect: " + c.result.message);
  }
  connection_ = std::move(c.connection);
  received_.clear();
  return DeviceResult::ok();
}

DeviceResult RobotiqSocketLink::transact(const std::string& line, bool is_set, std::string& reply) {
  if (DeviceResult r = ensureConnected(); !r) return r;
  const auto deadline = Clock::now() + options_.timeout;
  const NetResult sent = connection_.sendText(line, options_.timeout);
  if (!sent.ok()) {
    return fail(deviceStatusOf(sent.status, false),
                "sending " + quoted(line) + ": " + sent.message);
  }
  // Bounded by the deadline: each wait is the time left, and no wait is shorter than 1 ms.
  while (true) {
    // A line break after an "ack" (tolerated, not sent by the URCap) belongs to no reply.
    while (!received_.empty() && (received_.front() == '\n' || received_.front() == '\r')) {
      received_.erase(received_.begin());
    }
    if (is_set && received_.size() >= kRobotiqAck.size()) {
      reply.assign(received_.begin(), received_.begin() + kRobotiqAck.size());
      received_.erase(received_.begin(), received_.begin() + kRobotiqAck.size());
      return DeviceResult::ok();
    }
    if (!is_set) {
      const auto end = std::find(received_.begin(), received_.end(), '\n');
      if (end != received_.end()) {
        reply.assign(received_.begin(), end);
        received_.erase(received_.begin(), end + 1);
        return DeviceResult::ok();
      }
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      return fail(DeviceStatus::Timeout, "no reply to " + quoted(line) + " within " +
                                             std::to_string(options_.timeout.count()) + " ms");
    }
    const NetResult got = connection_.receiveSome(received_, 256, left);
    if (got.status == NetStatus::Timeout) continue;  // the deadline decides
    if (!got.ok()) {
      return fail(deviceStatusOf(got.status, false),
                  "waiting for the reply to " + quoted(line) + ": " + got.message);
    }
  }
}

DeviceResult RobotiqSocketLink::write(const RobotiqActionRequest& request) {
  std::vector<RobotiqSetting> settings{{RobotiqVariable::Act, request.activate ? 1 : 0}};
  if (request.auto_release) {
    settings.push_back({RobotiqVariable::Atr, 1});
    settings.push_back({RobotiqVariable::Ard, request.auto_release_direction ? 1 : 0});
  }
  settings.push_back({RobotiqVariable::Pos, request.position});
  settings.push_back({RobotiqVariable::Spe, request.speed});
  settings.push_back({RobotiqVariable::For, request.force});
  settings.push_back({RobotiqVariable::Gto, request.go_to ? 1 : 0});
  const std::string line = formatSet(settings);  // in range by construction: cannot throw
  std::lock_guard lock(mutex_);
  std::string reply;
  if (DeviceResult r = transact(line, true, reply); !r) return r;
  try {
    parseAck(line, reply);
  } catch (const ProtocolError& e) {
    return fail(DeviceStatus::Fault, e.what());
  }
  return DeviceResult::ok();
}

DeviceResult RobotiqSocketLink::get(RobotiqVariable variable, int& value) {
  const std::string line = formatGet(variable);
  std::string reply;
  if (DeviceResult r = transact(line, false, reply); !r) return r;
  try {
    value = parseGetReply(variable, reply);
  } catch (const ProtocolError& e) {
    return fail(DeviceStatus::Fault, e.what());
  }
  return DeviceResult::ok();
}

DeviceResult RobotiqSocketLink::read(RobotiqStatus& status) {
  std::lock_guard lock(mutex_);
  int sta = 0, obj = 0, flt = 0, pre = 0, pos = 0, act = 0, gto = 0;
  for (const auto& [variable, value] :
       {std::pair{RobotiqVariable::Sta, &sta}, std::pair{RobotiqVariable::Obj, &obj},
        std::pair{RobotiqVariable::Flt, &flt}, std::pair{RobotiqVariable::Pre, &pre},
        std::pair{RobotiqVariable::Pos, &pos}}) {
    if (DeviceResult r = get(variable, *value); !r) return r;
  }
  if (options_.has_act_gto) {
    if (DeviceResult r = get(RobotiqVariable::Act, act); !r) return r;
    if (DeviceResult r = get(RobotiqVariable::Gto, gto); !r) return r;
  } else {
    act = sta != 0 ? 1 : 0;
  }
  // parseGetReply checked every range, so the casts keep the values.
  RobotiqStatus s;
  s.activated = act != 0;
  s.go_to = gto != 0;
  s.activation = static_cast<RobotiqActivation>(sta);
  s.object = objectStatusFromCode(static_cast<std::uint8_t>(obj));
  s.fault = static_cast<std::uint8_t>(flt);
  s.requested_position = static_cast<std::uint8_t>(pre);
  s.position = static_cast<std::uint8_t>(pos);
  status = s;
  return DeviceResult::ok();
}

}  // namespace busboy
