// The RTDE frame every package shares (port 30004):
//   uint16 size   big-endian, counts the whole package including these 3 header bytes
//   uint8  type   one ASCII letter, PackageType below
//   payload       size - 3 bytes, big-endian numbers, no padding
// The package classes (rtde_control.h, rtde_setup.h, rtde_text_message.h, rtde_data_package.h)
// serialise to whole packages and parse whole packages through these two helpers, so the size and
// type checks live in one place.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "byte_io.h"

namespace busboy {

enum class RtdePackageType : std::uint8_t {
  RequestProtocolVersion = 'V',
  GetUrControlVersion = 'v',
  TextMessage = 'M',
  DataPackage = 'U',
  SetupOutputs = 'O',
  SetupInputs = 'I',
  Start = 'S',
  Pause = 'P',
};

// Layouts differ between RTDE protocol versions 1 and 2 (text message, setup replies, data
// packages); the client negotiates 2 and falls back to 1 only when the controller refuses.
enum class RtdeProtocol : std::uint8_t { V1 = 1, V2 = 2 };

inline constexpr std::size_t kRtdeHeaderSize = 3;
// The size field is a uint16: no package is longer.
inline constexpr std::size_t kRtdeMaxPackageSize = 65535;

// "'V' (0x56)" for messages.
std::string rtdeTypeName(std::uint8_t type);

// Starts a package: a placeholder size and the type. finishRtdePackage patches the size in and
// throws ProtocolError naming `what` when the payload made it longer than a uint16 can count.
ByteWriter beginRtdePackage(RtdePackageType type);
Bytes finishRtdePackage(ByteWriter& w, const char* what);

// Opens a whole package for parsing: checks that the size field equals bytes.size() and that
// the type is `type`, and returns a reader positioned at the first payload byte. Messages start
// with `what` ("RTDE text message").
ByteReader openRtdePackage(std::span<const std::uint8_t> bytes, RtdePackageType type,
                           const char* what);

// ByteReader::expectEnd with the last field named: "after version: 1 bytes more than its fields".
void expectRtdeEnd(const ByteReader& r, const char* last_field);

}  // namespace busboy
