// The dashboard port (29999) of busboy's controller emulator: sends the welcome line on accept,
// then answers each request line with one reply line in one write (ur_rtde reads a reply with a
// single read_some). Query commands are answered from the owner's view of the controller; action
// commands ask the owner what came of them (act) and answer that outcome's text; quit answers
// "Disconnected" and closes. A line the dashboard does not know goes first to the owner's
// `extra` callback -- the emulator's own fault-injection commands ("busboy protective_stop") --
// and is else answered as a controller answers an unknown command.
//
// Up to kDashboardSessions clients at once, each on a thread of its own, as a real controller
// takes several (the console's and an operator's terminal injecting a fault).
// Loopback unless told otherwise; port 0 takes a free one.
//
// Threading: a thread of its own accepts, one per client answers; the callbacks run on those,
// possibly at once, and must be thread-safe and not block. addedLatency() and dropClient() are safe
// from any thread. A callback that throws ends that client's session, never the emulator.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "dashboard/dashboard_protocol.h"
#include "net/client_loop.h"

namespace busboy {

struct DashboardCallbacks {
  // What the query commands report now; empty: a powered-off robot (DashboardView{}).
  std::function<DashboardView()> view;
  // What an action command (power on, play, load, unlock protective stop, ...) did; empty:
  // every action is Done. It must return an outcome the command can have (formatReply).
  std::function<DashboardOutcome(const DashboardRequest&)> act;
  // The reply line (with or without '\n') to a line the dashboard does not know, or nullopt to
  // answer it as unknown; empty: every such line is unknown.
  std::function<std::optional<std::string>(std::string_view line)> extra;
};

// Clients served at once: the console and, say, an operator's terminal injecting a fault.
inline constexpr int kDashboardSessions = 4;

class DashboardServer {
 public:
  struct Options {
    std::uint16_t port = 29999;  // 0: a free one
    std::string address = "127.0.0.1";
    // The first line; another text makes a server a client must refuse (fault injection).
    std::string welcome = std::string(kDashboardWelcome);
  };

  DashboardServer(Options options, DashboardCallbacks callbacks);
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;
  DashboardServer(DashboardServer&&) = delete;
  DashboardServer& operator=(DashboardServer&&) = delete;
  ~DashboardServer() = default;  // the loop closes the client and joins its thread

  std::uint16_t port() const { return loop_.port(); }
  // Each reply waits this long before it is sent, as over a slow network (0: none).
  void addedLatency(std::chrono::milliseconds latency) { latency_ms_ = latency.count(); }
  // Closes the client's connection at once, as a pulled cable does.
  void dropClient() { loop_.dropClient(); }
  std::uint64_t clientsServed() const { return loop_.clientsServed(); }
  std::uint64_t requestsAnswered() const { return answered_.load(); }

 private:
  void serve(TcpConnection& client);
  // The reply to one line, and whether the connection closes after it (quit).
  std::string answer(std::string_view line, bool& close_after);
  // Sleeps the added latency in short slices; false when stopping or dropping meanwhile.
  bool waitLatency();

  Options options_;
  DashboardCallbacks callbacks_;
  std::atomic<std::int64_t> latency_ms_{0};
  std::atomic<std::uint64_t> answered_{0};
  ClientLoop loop_;  // last: its thread uses the members above
};

}  // namespace busboy
