// Big-endian bytes in and out, as every UR binary protocol (RTDE, primary interface) and Modbus
// frame carries its numbers. The reader checks every read against what is left and throws a
// ProtocolError naming the package, the field and the byte offset, so a short or corrupt
// package never reads past its end.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace busboy {

// A package or frame that cannot be what it claims; the message says which and where.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Bytes = std::vector<std::uint8_t>;

class ByteWriter {
 public:
  ByteWriter() = default;
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v);             // IEEE 754 binary64, big-endian
  void text(std::string_view s);  // the characters, no length, no terminator
  void raw(std::span<const std::uint8_t> b) { bytes_.insert(bytes_.end(), b.begin(), b.end()); }
  // Overwrites the big-endian uint16 at `offset` (a size field known once the payload is written).
  void patchU16(std::size_t offset, std::uint16_t v);
  std::size_t size() const { return bytes_.size(); }
  const Bytes& bytes() const { return bytes_; }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class ByteReader {
 public:
  // `what` names the package in messages ("RTDE text message").
  ByteReader(std::span<const std::uint8_t> bytes, std::string what)
      : bytes_(bytes), what_(std::move(what)) {}
  std::uint8_t u8(const char* field);
  std::uint16_t u16(const char* field);
  std::uint32_t u32(const char* field);
  std::uint64_t u64(const char* field);
  std::int32_t i32(const char* field) { return static_cast<std::int32_t>(u32(field)); }
  double f64(const char* field);
  std::string text(std::size_t n, const char* field);
  std::string rest(const char* field);  // everything left, as text
  std::size_t offset() const { return at_; }
  std::size_t left() const { return bytes_.size() - at_; }
  // Throws unless every byte was read: a package longer than its fields is corrupt.
  void expectEnd() const;
  [[noreturn]] void fail(const std::string& why) const;

 private:
  void need(std::size_t n, const char* field) const;

  std::span<const std::uint8_t> bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

// "00 05 56 00 02" for logs and messages.
std::string hex(std::span<const std::uint8_t> bytes);

}  // namespace busboy
