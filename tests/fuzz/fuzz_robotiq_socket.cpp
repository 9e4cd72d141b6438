// Fuzz target: the Robotiq URCap socket's replies (port 63352, robotiq/robotiq_socket.h) as
// RobotiqSocketLink parses them: the first byte picks the variable a GET asked for, the rest is
// the reply, checked as a GET's and as a SET's "ack"; the line also goes through the emulator's
// request parser, which reads lines from clients.
// A bug: anything but ProtocolError escaping a parser, a GET value outside its variable's range,
// or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "robotiq/robotiq_socket.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace busboy;
  if (size == 0) return 0;
  const auto variable =
      static_cast<RobotiqVariable>(data[0] % (static_cast<int>(RobotiqVariable::Flt) + 1));
  const std::string_view reply(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const int value = parseGetReply(variable, reply);
    if (value < 0 || value > maxValue(variable)) std::abort();
  } catch (const ProtocolError&) {
  }
  try {
    parseAck("SET POS 128 SPE 255 FOR 150 GTO 1\n", reply);
  } catch (const ProtocolError&) {
  }
  try {
    const RobotiqSocketRequest request = parseSocketRequest(reply);
    if (request.kind == RobotiqSocketRequest::Kind::Set) {
      (void)formatSet(request.settings);  // what was accepted must be sendable
    } else {
      (void)formatGet(request.variable);
    }
  } catch (const ProtocolError&) {
  }
  return 0;
}
