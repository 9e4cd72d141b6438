#include "rtde/rtde_control.h"

namespace busboy {
namespace {

using PT = RtdePackageType;

Bytes empty(PT type, const char* what) {
  ByteWriter w = beginRtdePackage(type);
  return finishRtdePackage(w, what);
}

void parseEmpty(std::span<const std::uint8_t> bytes, PT type, const char* what) {
  expectRtdeEnd(openRtdePackage(bytes, type, what), "type");
}

Bytes acceptedReply(PT type, bool yes, const char* what) {
  ByteWriter w = beginRtdePackage(type);
  w.u8(yes ? 1 : 0);
  return finishRtdePackage(w, what);
}

// A reply of one byte: 1 or 0. Any other value means the package is not what we think it is.
bool parseAccepted(std::span<const std::uint8_t> bytes, PT type, const char* what) {
  ByteReader r = openRtdePackage(bytes, type, what);
  const std::uint8_t a = r.u8("accepted");
  if (a > 1) r.fail("accepted: " + std::to_string(a) + ", not 0 or 1");
  expectRtdeEnd(r, "accepted");
  return a == 1;
}

constexpr const char* kVersion = "RTDE request protocol version";
constexpr const char* kVersionReply = "RTDE request protocol version reply";
constexpr const char* kUrControl = "RTDE get URControl version";
constexpr const char* kUrControlReply = "RTDE get URControl version reply";
constexpr const char* kStart = "RTDE start";
constexpr const char* kStartReply = "RTDE start reply";
constexpr const char* kPause = "RTDE pause";
constexpr const char* kPauseReply = "RTDE pause reply";

}  // namespace

Bytes RtdeRequestProtocolVersion::serialize() const {
  ByteWriter w = beginRtdePackage(PT::RequestProtocolVersion);
  w.u16(version);
  return finishRtdePackage(w, kVersion);
}

RtdeRequestProtocolVersion RtdeRequestProtocolVersion::parse(std::span<const std::uint8_t> bytes) {
  ByteReader r = openRtdePackage(bytes, PT::RequestProtocolVersion, kVersion);
  RtdeRequestProtocolVersion p;
  p.version = r.u16("version");
  expectRtdeEnd(r, "version");
  return p;
}

Bytes RtdeRequestProtocolVersionReply::serialize() const {
  return acceptedReply(PT::RequestProtocolVersion, this->accepted, kVersionReply);
}

RtdeRequestProtocolVersionReply RtdeRequestProtocolVersionReply::parse(
    std::span<const std::uint8_t> bytes) {
  return {parseAccepted(bytes, PT::RequestProtocolVersion, kVersionReply)};
}

Bytes RtdeGetUrControlVersion::serialize() const {
  return empty(PT::GetUrControlVersion, kUrControl);
}

RtdeGetUrControlVersion RtdeGetUrControlVersion::parse(std::span<const std::uint8_t> bytes) {
  parseEmpty(bytes, PT::GetUrControlVersion, kUrControl);
  return {};
}

Bytes RtdeGetUrControlVersionReply::serialize() const {
  ByteWriter w = beginRtdePackage(PT::GetUrControlVersion);
  w.u32(major);
  w.u32(minor);
  w.u32(bugfix);
  w.u32(build);
  return finishRtdePackage(w, kUrControlReply);
}

RtdeGetUrControlVersionReply RtdeGetUrControlVersionReply::parse(
    std::span<const std::uint8_t> bytes) {
  ByteReader r = openRtdePackage(bytes, PT::GetUrControlVersion, kUrControlReply);
  RtdeGetUrControlVersionReply p;
  p.major = r.u32("major");
  p.minor = r.u32("minor");
  p.bugfix = r.u32("bugfix");
  p.build = r.u32("build");
  expectRtdeEnd(r, "build");
  return p;
}

Bytes RtdeStart::serialize() const { return empty(PT::Start, kStart); }

RtdeStart RtdeStart::parse(std::span<const std::uint8_t> bytes) {
  parseEmpty(bytes, PT::Start, kStart);
  return {};
}

Bytes RtdeStartReply::serialize() const {
  return acceptedReply(PT::Start, this->accepted, kStartReply);
}

RtdeStartReply RtdeStartReply::parse(std::span<const std::uint8_t> bytes) {
  return {parseAccepted(bytes, PT::Start, kStartReply)};
}

Bytes RtdePause::serialize() const { return empty(PT::Pause, kPause); }

RtdePause RtdePause::parse(std::span<const std::uint8_t> bytes) {
  parseEmpty(bytes, PT::Pause, kPause);
  return {};
}

Bytes RtdePauseReply::serialize() const {
  return acceptedReply(PT::Pause, this->accepted, kPauseReply);
}

RtdePauseReply RtdePauseReply::parse(std::span<const std::uint8_t> bytes) {
  return {parseAccepted(bytes, PT::Pause, kPauseReply)};
}

}  // namespace busboy
