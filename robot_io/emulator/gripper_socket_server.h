// The Robotiq URCap's socket server (port 63352 on the robot; digest 6.1, robotiq_socket.h) as
// busboy's emulator plays it, over an EmulatedGripper: "SET <VAR> <int> ...\n" applies all its
// values in one action request and answers "ack"; "GET <VAR>\n" answers "<VAR> <int>\n". A line
// that cannot be parsed gets no answer (a real URCap stays silent; the client times out) and is
// counted. Clients are served one after another, a new one as soon as the old one closed.
// Loopback unless told otherwise; port 0 takes a free one.
//
// Threading: a thread of its own accepts and answers, joined by the destructor within about
// 50 ms (accept and receive wait with timeouts). addedLatency() is safe from any thread. A
// failure while serving ends that client's session, never the emulator.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "emulator/emulated_gripper.h"
#include "net/client_loop.h"

namespace busboy {

class GripperSocketServer {
 public:
  struct Options {
    std::uint16_t port = 63352;  // 0: a free one
    std::string address = "127.0.0.1";
  };

  // Binds at once (std::runtime_error naming the address when it cannot); `gripper` must
  // outlive the server.
  GripperSocketServer(EmulatedGripper& gripper, Options options);
  explicit GripperSocketServer(EmulatedGripper& gripper)
      : GripperSocketServer(gripper, Options{}) {}
  GripperSocketServer(const GripperSocketServer&) = delete;
  GripperSocketServer& operator=(const GripperSocketServer&) = delete;
  GripperSocketServer(GripperSocketServer&&) = delete;
  GripperSocketServer& operator=(GripperSocketServer&&) = delete;
  ~GripperSocketServer() = default;

  std::uint16_t port() const { return loop_.port(); }
  // A slow network: every reply waits this long first (0 for none).
  void addedLatency(std::chrono::milliseconds latency) { latency_ms_ = latency.count(); }
  std::uint64_t linesAnswered() const { return answered_.load(); }
  std::uint64_t badLines() const { return bad_.load(); }  // unanswered: not a request
  std::uint64_t clientsServed() const { return loop_.clientsServed(); }

 private:
  void serve(TcpConnection& client);
  // The reply to one line; empty for a line that cannot be parsed.
  std::string answer(const std::string& line);

  EmulatedGripper& gripper_;
  std::atomic<std::int64_t> latency_ms_{0};
  std::atomic<std::uint64_t> answered_{0};
  std::atomic<std::uint64_t> bad_{0};
  ClientLoop loop_;  // last: its thread uses the members above
};

}  // namespace busboy
