#include "byte_io.h"

#include <bit>
#include <cstdio>

namespace busboy {

void ByteWriter::u16(std::uint16_t v) {
  u8(static_cast<std::uint8_t>(v >> 8));
  u8(static_cast<std::uint8_t>(v));
}

void ByteWriter::u32(std::uint32_t v) {
  u16(static_cast<std::uint16_t>(v >> 16));
  u16(static_cast<std::uint16_t>(v));
}

void ByteWriter::u64(std::uint64_t v) {
  u32(static_cast<std::uint32_t>(v >> 32));
  u32(static_cast<std::uint32_t>(v));
}

void ByteWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }

void ByteWriter::text(std::string_view s) {
  for (char c : s) u8(static_cast<std::uint8_t>(c));
}

void ByteWriter::patchU16(std::size_t offset, std::uint16_t v) {
  if (offset + 2 > bytes_.size())
    throw ProtocolError("patch at byte " + std::to_string(offset) + " past the end");
  bytes_[offset] = static_cast<std::uint8_t>(v >> 8);
  bytes_[offset + 1] = static_cast<std::uint8_t>(v);
}

void ByteReader::fail(const std::string& why) const {
  throw ProtocolError(what_ + ": " + why + " (at byte " + std::to_string(at_) + " of " +
                      std::to_string(bytes_.size()) + ")");
}

void ByteReader::need(std::size_t n, const char* field) const {
  if (left() < n) {
    fail(std::string(field) + ": needs " + std::to_string(n) + " bytes, " + std::to_string(left()) +
         " left");
  }
}

std::uint8_t ByteReader::u8(const char* field) {
  need(1, field);
  return bytes_[at_++];
}

std::uint16_t ByteReader::u16(const char* field) {
  need(2, field);
  const auto v = static_cast<std::uint16_t>((bytes_[at_] << 8) | bytes_[at_ + 1]);
  at_ += 2;
  return v;
}

std::uint32_t ByteReader::u32(const char* field) {
  need(4, field);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | bytes_[at_++];
  return v;
}

std::uint64_t ByteReader::u64(const char* field) {
  need(8, field);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | bytes_[at_++];
  return v;
}

double ByteReader::f64(const char* field) { return std::bit_cast<double>(u64(field)); }

std::string ByteReader::text(std::size_t n, const char* field) {
  need(n, field);
  std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
  at_ += n;
  return s;
}

std::string ByteReader::rest(const char* field) { return text(left(), field); }

void ByteReader::expectEnd() const {
  if (left() != 0) fail(std::to_string(left()) + " bytes more than its fields");
}

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  char b[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(b, sizeof b, i == 0 ? "%02X" : " %02X", bytes[i]);
    out += b;
  }
  return out;
}

}  // namespace busboy
