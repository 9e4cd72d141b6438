// Splits the byte stream of an RTDE connection into whole packages: feed what a socket read
// returned, take out every package it completed. A package is the uint16 size (counting its
// 3-byte header), the type byte and size - 3 payload bytes (rtde_package.h).
// A size below 3 or above the reader's maximum cannot be honoured and leaves the stream out of
// step for good: next() throws ProtocolError, and keeps throwing until reset().
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "byte_io.h"
#include "rtde/rtde_package.h"

namespace busboy {

class RtdeStreamReader {
 public:
  // `max_package_size` in bytes, header included; 3..65535. The default fits every setup reply
  // and data package of the known fields with room to spare.
  explicit RtdeStreamReader(std::size_t max_package_size = 4096);

  RtdeStreamReader(const RtdeStreamReader&) = default;
  RtdeStreamReader(RtdeStreamReader&&) = default;
  RtdeStreamReader& operator=(const RtdeStreamReader&) = default;
  RtdeStreamReader& operator=(RtdeStreamReader&&) = default;
  ~RtdeStreamReader() = default;

  void feed(std::span<const std::uint8_t> bytes);
  // The next whole package, header included, or nullopt while it is incomplete.
  std::optional<Bytes> next();
  // Bytes fed and not yet taken out.
  std::size_t buffered() const { return buffer_.size() - start_; }
  // Forgets everything buffered and any error (after a reconnect).
  void reset();

 private:
  std::size_t max_;
  Bytes buffer_;
  std::size_t start_ = 0;       // first byte not yet taken out
  std::string error_;           // non-empty once the stream went out of step
  std::uint64_t consumed_ = 0;  // stream offset of buffer_[start_], for messages
};

}  // namespace busboy
