#include "emulator/gripper_socket_server.h"

#include <algorithm>
#include <thread>
#include <vector>

#include "robotiq/robotiq_socket.h"

namespace busboy {
namespace {

using namespace std::chrono_literals;

// A URCap line is a few words; anything this long without a line break is not a request.
constexpr std::size_t kMaxRequestLine = 1024;

}  // namespace

GripperSocketServer::GripperSocketServer(EmulatedGripper& gripper, Options options)
    : gripper_(gripper),
      loop_(options.port, options.address, [this](TcpConnection& client) { serve(client); }) {}

void GripperSocketServer::serve(TcpConnection& client) {
  std::vector<std::uint8_t> buffer;
  while (!loop_.sessionOver()) {  // never dropped: only the destructor ends a session
    const NetResult got = client.receiveSome(buffer, 4096, 20ms);
    if (got.status == NetStatus::Closed || got.status == NetStatus::Error) return;
    // Several requests may share one send: answer each line in order.
    auto end = std::find(buffer.begin(), buffer.end(), '\n');
    while (end != buffer.end() && !loop_.sessionOver()) {
      const std::string line(buffer.begin(), end + 1);
      buffer.erase(buffer.begin(), end + 1);
      const std::string reply = answer(line);
      if (!reply.empty()) {
        // The sleep is cut into short steps so the destructor is never kept waiting long.
        const auto until =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(latency_ms_.load());
        while (!loop_.sessionOver() && std::chrono::steady_clock::now() < until)
          std::this_thread::sleep_for(2ms);
        ++answered_;  // before the send: a client that got the reply sees it counted
        if (!client.sendText(reply, 1000ms).ok()) return;
      }
      end = std::find(buffer.begin(), buffer.end(), '\n');
    }
    if (buffer.size() > kMaxRequestLine) {
      ++bad_;
      buffer.clear();
    }
  }
}

std::string GripperSocketServer::answer(const std::string& line) {
  RobotiqSocketRequest request;
  try {
    request = parseSocketRequest(line);
  } catch (const ProtocolError&) {
    ++bad_;
    return {};
  }
  if (request.kind == RobotiqSocketRequest::Kind::Set) {
    // One SET is one action request: the values not named keep what was requested before.
    RobotiqActionRequest r = gripper_.lastRequest();
    for (const RobotiqSetting& s : request.settings) {
      const auto byte = static_cast<std::uint8_t>(s.value);  // parseSocketRequest checked 0..255
      switch (s.variable) {
        case RobotiqVariable::Act: r.activate = s.value != 0; break;
        case RobotiqVariable::Gto: r.go_to = s.value != 0; break;
        case RobotiqVariable::Atr: r.auto_release = s.value != 0; break;
        case RobotiqVariable::Ard: r.auto_release_direction = s.value != 0; break;
        case RobotiqVariable::Pos: r.position = byte; break;
        case RobotiqVariable::Spe: r.speed = byte; break;
        case RobotiqVariable::For: r.force = byte; break;
        default: break;  // read-only ones are refused by parseSocketRequest
      }
    }
    gripper_.request(r);
    return std::string(kRobotiqAck);
  }
  const RobotiqStatus s = gripper_.status();
  const RobotiqActionRequest r = gripper_.lastRequest();
  int value = 0;
  switch (request.variable) {
    case RobotiqVariable::Act: value = s.activated; break;
    case RobotiqVariable::Gto: value = s.go_to; break;
    case RobotiqVariable::Atr: value = r.auto_release; break;
    case RobotiqVariable::Ard: value = r.auto_release_direction; break;
    case RobotiqVariable::Pos: value = s.position; break;
    case RobotiqVariable::Spe: value = r.speed; break;
    case RobotiqVariable::For: value = r.force; break;
    case RobotiqVariable::Sta: value = static_cast<int>(s.activation); break;
    case RobotiqVariable::Pre: value = s.requested_position; break;
    case RobotiqVariable::Obj: value = objectStatusCode(s.object); break;
    case RobotiqVariable::Flt: value = s.fault; break;
  }
  return formatGetReply(request.variable, value);
}

}  // namespace busboy
