#include "rtde/rtde_package.h"

#include <cstdio>

namespace busboy {

std::string rtdeTypeName(std::uint8_t type) {
  char b[16];
  if (type >= 0x20 && type < 0x7F) {
    std::snprintf(b, sizeof b, "'%c' (0x%02X)", static_cast<char>(type), type);
  } else {
    std::snprintf(b, sizeof b, "0x%02X", type);
  }
  return b;
}

ByteWriter beginRtdePackage(RtdePackageType type) {
  ByteWriter w;
  w.u16(0);
  w.u8(static_cast<std::uint8_t>(type));
  return w;
}

Bytes finishRtdePackage(ByteWriter& w, const char* what) {
  if (w.size() > kRtdeMaxPackageSize) {
    throw ProtocolError(std::string(what) + ": " + std::to_string(w.size()) +
                        " bytes do not fit the uint16 size field");
  }
  w.patchU16(0, static_cast<std::uint16_t>(w.size()));
  return w.take();
}

ByteReader openRtdePackage(std::span<const std::uint8_t> bytes, RtdePackageType type,
                           const char* what) {
  ByteReader r(bytes, what);
  const std::uint16_t size = r.u16("size");
  const std::uint8_t got = r.u8("type");
  if (got != static_cast<std::uint8_t>(type)) {
    r.fail("type: " + rtdeTypeName(got) + ", expected " +
           rtdeTypeName(static_cast<std::uint8_t>(type)));
  }
  if (size != bytes.size()) {
    r.fail("size: field says " + std::to_string(size) + " bytes, package has " +
           std::to_string(bytes.size()));
  }
  return r;
}

void expectRtdeEnd(const ByteReader& r, const char* last_field) {
  if (r.left() != 0) {
    r.fail(std::string("after ") + last_field + ": " + std::to_string(r.left()) +
           " bytes more than its fields");
  }
}

}  // namespace busboy
