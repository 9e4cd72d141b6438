#include "rtde/rtde_stream_reader.h"

#include <algorithm>
#include <stdexcept>

namespace busboy {

RtdeStreamReader::RtdeStreamReader(std::size_t max_package_size) : max_(max_package_size) {
  if (max_ < kRtdeHeaderSize || max_ > kRtdeMaxPackageSize) {
    throw std::invalid_argument("RTDE stream reader: maximum package size " + std::to_string(max_) +
                                " is outside 3..65535");
  }
}

void RtdeStreamReader::feed(std::span<const std::uint8_t> bytes) {
  // Drop what was taken out before growing, so the buffer stays about one package long.
  if (start_ > 0 && (start_ == buffer_.size() || start_ >= 4096)) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<Bytes> RtdeStreamReader::next() {
  if (!error_.empty()) throw ProtocolError(error_);
  if (buffered() < 2) return std::nullopt;
  const std::size_t size = static_cast<std::size_t>(buffer_[start_] << 8 | buffer_[start_ + 1]);
  if (size < kRtdeHeaderSize || size > max_) {
    const std::size_t shown = std::min<std::size_t>(buffered(), kRtdeHeaderSize);
    error_ = "RTDE stream: size: " + std::to_string(size) + " at stream byte " +
             std::to_string(consumed_) + " is outside 3.." + std::to_string(max_) + " (" +
             hex(std::span<const std::uint8_t>(buffer_).subspan(start_, shown)) + ")";
    throw ProtocolError(error_);
  }
  if (buffered() < size) return std::nullopt;
  const auto first = buffer_.begin() + static_cast<std::ptrdiff_t>(start_);
  Bytes package(first, first + static_cast<std::ptrdiff_t>(size));
  start_ += size;
  consumed_ += size;
  return package;
}

void RtdeStreamReader::reset() {
  buffer_.clear();
  start_ = 0;
  error_.clear();
  consumed_ = 0;
}

}  // namespace busboy
