#include "rtde/rtde_text_message.h"

namespace busboy {
namespace {

constexpr const char* kTextMessage = "RTDE text message";

void writeShortText(ByteWriter& w, const std::string& s, const char* field) {
  if (s.size() > 255) {
    throw ProtocolError(std::string(kTextMessage) + ": " + field + ": " + std::to_string(s.size()) +
                        " bytes, its uint8 length counts at most 255");
  }
  w.u8(static_cast<std::uint8_t>(s.size()));
  w.text(s);
}

RtdeTextLevel readLevel(ByteReader& r) {
  const std::uint8_t l = r.u8("level");
  if (l > 3)
    r.fail("level: " + std::to_string(l) + " is none of 0..3 (exception, error, warning, info)");
  return static_cast<RtdeTextLevel>(l);
}

}  // namespace

Bytes RtdeTextMessage::serialize(RtdeProtocol protocol) const {
  ByteWriter w = beginRtdePackage(RtdePackageType::TextMessage);
  if (protocol == RtdeProtocol::V2) {
    writeShortText(w, message, "message");
    writeShortText(w, source, "source");
    w.u8(static_cast<std::uint8_t>(level));
  } else {
    if (!source.empty())
      throw ProtocolError(std::string(kTextMessage) + ": source: protocol 1 has none");
    w.u8(static_cast<std::uint8_t>(level));
    w.text(message);
  }
  return finishRtdePackage(w, kTextMessage);
}

RtdeTextMessage RtdeTextMessage::parse(std::span<const std::uint8_t> bytes, RtdeProtocol protocol) {
  ByteReader r = openRtdePackage(bytes, RtdePackageType::TextMessage, kTextMessage);
  RtdeTextMessage m;
  if (protocol == RtdeProtocol::V2) {
    m.message = r.text(r.u8("message length"), "message");
    m.source = r.text(r.u8("source length"), "source");
    m.level = readLevel(r);
    expectRtdeEnd(r, "level");
  } else {
    m.level = readLevel(r);
    m.message = r.rest("message");
  }
  return m;
}

}  // namespace busboy
