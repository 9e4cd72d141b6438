// The RTDE port (30004) of busboy's controller emulator: answers the protocol version request
// (version 2), the controller version, output and input setups (the canonical types of the known
// fields; NOT_FOUND for others; input recipes numbered 1, 2, ... per connection as a controller
// does), start and pause, and streams data packages at the set-up frequency between start and
// pause with the values its owner gives. One client at a time. Loopback unless told otherwise.
//
// Threading: a thread of its own accepts, answers and streams; the callbacks run on it and must
// not block. Fault injection (dropClient) is safe from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "net/client_loop.h"
#include "rtde/rtde_control.h"
#include "rtde/rtde_data_package.h"

namespace busboy {

class RtdeServer {
 public:
  // The values of the output fields `names` now, in that order, all from one sample of the
  // controller: a controller fills a package in one control cycle, so a package never pairs a
  // register written at a move's end with joints read before it. Each value of its field's
  // canonical type (another type, or a missing value, is sent as the type's default and counted
  // in wrongValues()).
  using Outputs = std::function<std::vector<RtdeValue>(const std::vector<std::string>& names)>;
  // An input data package the client sent (speed slider, input registers).
  using Inputs = std::function<void(const RtdeDataPackage& inputs)>;

  struct Options {
    std::uint16_t port = 30004;  // 0: a free one
    std::string address = "127.0.0.1";
    RtdeGetUrControlVersionReply version{5, 12, 2, 0};
    double max_frequency = 500.0;  // Hz: e-Series; 125 for a CB3
  };

  RtdeServer(Options options, Outputs outputs, Inputs inputs);
  RtdeServer(const RtdeServer&) = delete;
  RtdeServer& operator=(const RtdeServer&) = delete;
  RtdeServer(RtdeServer&&) = delete;
  RtdeServer& operator=(RtdeServer&&) = delete;
  ~RtdeServer() = default;

  std::uint16_t port() const { return loop_.port(); }
  // Closes the client's connection at once, as a pulled cable does.
  void dropClient() { loop_.dropClient(); }
  std::uint64_t packagesSent() const { return sent_.load(); }
  std::uint64_t wrongValues() const { return wrong_.load(); }

 private:
  void serve(TcpConnection& client);

  Options options_;
  Outputs outputs_;
  Inputs inputs_;
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> wrong_{0};
  ClientLoop loop_;  // last: its thread uses the members above
};

}  // namespace busboy
