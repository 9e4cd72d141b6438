// RTDE text message (M): the controller's log line to the client (and, rarely, a client's to the
// controller). Layouts:
//   protocol 2   size u16 | 'M' | uint8 message length | message | uint8 source length | source |
//                uint8 level
//   protocol 1   size u16 | 'M' | uint8 level | message (the rest of the package; no source)
// Example: 00 0B 4D 02 68 69 03 73 72 63 03 = "hi" from "src", INFO.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "byte_io.h"
#include "rtde/rtde_package.h"

namespace busboy {

enum class RtdeTextLevel : std::uint8_t { Exception = 0, Error = 1, Warning = 2, Info = 3 };

struct RtdeTextMessage {
  std::string message;
  std::string source;  // empty in protocol 1
  RtdeTextLevel level = RtdeTextLevel::Info;

  // Throws ProtocolError when message or source is longer than its uint8 length (255 bytes), or
  // a protocol 1 message would carry a source.
  Bytes serialize(RtdeProtocol protocol = RtdeProtocol::V2) const;
  // Refuses a level outside 0..3 and lengths that disagree with the package.
  static RtdeTextMessage parse(std::span<const std::uint8_t> bytes,
                               RtdeProtocol protocol = RtdeProtocol::V2);
};

}  // namespace busboy
