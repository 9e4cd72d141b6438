// The primary (30001) or secondary (30002) port of busboy's controller emulator: on connect it
// sends the version message, then every period (100 ms, the controller's 10 Hz) a ROBOT_STATE
// package with the mode, joint and kinematics sub-packages its owner gives, followed by the key
// messages the owner hands over (PROGRAM_XXX_STARTED, ...), each as a ROBOT_MESSAGE package.
// What the client sends is URScript text (ur-robotiq-protocols.md section 4.2); the server cuts
// it into programs and hands each whole one to its owner:
//
//   - a `def name():` (or `sec name():`) block up to its matching `end`, nesting counted over
//     the block openers (def, sec, thread, if, while, for: a first word of those and a line
//     ending ':'; elif/else do not nest), indentation ignored;
//   - any other non-blank line outside such a block, on its own (a secondary one-liner such as
//     `stopj(2)`).
//
// A program is complete only at its line's '\n', as on a controller, which does not run a
// script without it; TCP may split the text anywhere. One client at a time: the next is
// accepted when the previous one closed. Loopback unless told otherwise; port 0 takes a free one.
//
// Threading: a thread of its own accepts, streams and reads; the callbacks run on it and must
// not block. dropClient() and addedLatency() are safe from any thread. A callback that throws
// ends that client's session, never the emulator.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "net/client_loop.h"
#include "primary/primary_packages.h"

namespace busboy {

// The controller's state as the primary interface reports it each period.
struct PrimarySnapshot {
  RobotModeData mode;
  JointData joints{};
  KinematicsInfo kinematics;
  // Sent once each, after this period's state; the callback hands each message over once.
  std::vector<KeyMessage> messages;
};

// Cuts URScript text into programs (the rules above); exposed so they are tested on their own.
class UrScriptSplitter {
 public:
  // The programs completed by `text`, each with its lines' '\n'.
  std::vector<std::string> feed(std::string_view text);
  // Bytes received that belong to no complete program yet.
  std::size_t pending() const { return line_.size() + program_.size(); }

 private:
  std::string line_;     // the current line so far
  std::string program_;  // the def block so far, whole lines
  int depth_ = 0;        // open blocks of the def block
};

class PrimaryServer {
 public:
  using Snapshot = std::function<PrimarySnapshot()>;
  using Program = std::function<void(std::string program)>;

  struct Options {
    std::uint16_t port = 30001;  // 0: a free one; 30002 for the secondary interface
    std::string address = "127.0.0.1";
    VersionMessage version{0, -2, "URControl", 5, 12, 0, 0, "13-03-2024, 10:00:00"};
    std::chrono::milliseconds period{100};  // the controller's 10 Hz
  };

  PrimaryServer(Options options, Snapshot snapshot, Program program);
  PrimaryServer(const PrimaryServer&) = delete;
  PrimaryServer& operator=(const PrimaryServer&) = delete;
  PrimaryServer(PrimaryServer&&) = delete;
  PrimaryServer& operator=(PrimaryServer&&) = delete;
  ~PrimaryServer() = default;  // the loop closes the client and joins its thread

  std::uint16_t port() const { return loop_.port(); }
  // Every package leaves this much later than it was made, as over a slow network (0: none).
  void addedLatency(std::chrono::milliseconds latency) { latency_ms_ = latency.count(); }
  // Closes the client's connection at once, as a pulled cable does.
  void dropClient() { loop_.dropClient(); }
  std::uint64_t statesSent() const { return states_.load(); }
  std::uint64_t programsReceived() const { return programs_.load(); }
  std::uint64_t clientsServed() const { return loop_.clientsServed(); }

 private:
  void serve(TcpConnection& client);

  Options options_;
  Snapshot snapshot_;
  Program program_;
  std::atomic<std::int64_t> latency_ms_{0};
  std::atomic<std::uint64_t> states_{0};
  std::atomic<std::uint64_t> programs_{0};
  ClientLoop loop_;  // last: its thread uses the members above
};

}  // namespace busboy
