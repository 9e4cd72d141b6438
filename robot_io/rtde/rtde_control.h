// The RTDE handshake and control packages without fields of their own. Byte layouts (whole
// packages, big-endian; the same in protocol versions 1 and 2):
//   request protocol version   00 05 56 | uint16 version          e.g. 00 05 56 00 02
//   its reply                  00 04 56 | uint8 accepted (1/0)    e.g. 00 04 56 01
//   get URControl version      00 03 76
//   its reply                  00 13 76 | uint32 major, minor, bugfix, build
//   start                      00 03 53          reply 00 04 53 | uint8 accepted
//   pause                      00 03 50          reply 00 04 50 | uint8 accepted
// parse takes a whole package (header included) and throws ProtocolError, naming the package and
// the field, on a short, long or corrupt package, a wrong type or a size field that disagrees.
#pragma once

#include <cstdint>
#include <span>

#include "byte_io.h"
#include "rtde/rtde_package.h"

namespace busboy {

struct RtdeRequestProtocolVersion {
  std::uint16_t version = 2;
  Bytes serialize() const;
  static RtdeRequestProtocolVersion parse(std::span<const std::uint8_t> bytes);
};

// The reply to V (and the S and P replies below): one byte, 1 accepted, 0 refused; anything else
// is corrupt.
struct RtdeRequestProtocolVersionReply {
  bool accepted = false;
  Bytes serialize() const;
  static RtdeRequestProtocolVersionReply parse(std::span<const std::uint8_t> bytes);
};

struct RtdeGetUrControlVersion {
  Bytes serialize() const;
  static RtdeGetUrControlVersion parse(std::span<const std::uint8_t> bytes);
};

// The controller's software version, e.g. 5.12.2.0 (CB3 controllers report major 3).
struct RtdeGetUrControlVersionReply {
  std::uint32_t major = 0;
  std::uint32_t minor = 0;
  std::uint32_t bugfix = 0;
  std::uint32_t build = 0;
  Bytes serialize() const;
  static RtdeGetUrControlVersionReply parse(std::span<const std::uint8_t> bytes);
};

// Start asks the controller to send output data packages at the setup frequency; pause stops them.
struct RtdeStart {
  Bytes serialize() const;
  static RtdeStart parse(std::span<const std::uint8_t> bytes);
};

struct RtdeStartReply {
  bool accepted = false;
  Bytes serialize() const;
  static RtdeStartReply parse(std::span<const std::uint8_t> bytes);
};

struct RtdePause {
  Bytes serialize() const;
  static RtdePause parse(std::span<const std::uint8_t> bytes);
};

struct RtdePauseReply {
  bool accepted = false;
  Bytes serialize() const;
  static RtdePauseReply parse(std::span<const std::uint8_t> bytes);
};

}  // namespace busboy
