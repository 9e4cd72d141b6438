// The primary (30001) or secondary (30002) interface's client: connects, then a receive thread
// of its own splits the stream into packages (PrimaryStream) and keeps the newest robot mode,
// joint and kinematics sub-packages, each with the time it came, the version message the
// controller sends on connect, and the key messages (PROGRAM_XXX_STARTED / _STOPPED, ...) until
// they are taken. sendScript() sends URScript text for the controller to run.
//
// A package that does not parse is counted and its text kept (parseErrors(), lastParseError()),
// and the stream goes on: its size header was sound, so the next package starts where it ends.
// A size header that is not (the stream out of step) cannot be resynchronised safely and ends
// the connection as lost. Lost, too: the connection closed or broke, or no package came for the
// watchdog's time (1 s; the controller sends its state at 10 Hz). The client never reconnects
// by itself.
//
// Threading: connect() and disconnect() from one thread; everything else from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "net/tcp.h"
#include "primary/primary_packages.h"

namespace busboy {

inline constexpr std::uint16_t kPrimaryPort = 30001;
inline constexpr std::uint16_t kSecondaryPort = 30002;

class PrimaryClient {
 public:
  // A value and when the receive thread got it.
  template <typename T>
  struct Timed {
    T value;
    std::chrono::steady_clock::time_point at;
  };

  // `watchdog`: lost after this long without any package.
  explicit PrimaryClient(std::chrono::milliseconds watchdog = std::chrono::milliseconds(1000));
  PrimaryClient(const PrimaryClient&) = delete;
  PrimaryClient& operator=(const PrimaryClient&) = delete;
  PrimaryClient(PrimaryClient&&) = delete;
  PrimaryClient& operator=(PrimaryClient&&) = delete;
  ~PrimaryClient();  // disconnects

  // Connects within `timeout` and starts the receive thread; what was kept from an earlier
  // connection is cleared. `host` as TcpConnection::connect takes it (dotted IPv4).
  NetResult connect(const std::string& host, std::uint16_t port = kPrimaryPort,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
  // Stops and joins the receive thread and closes the connection.
  void disconnect();

  std::optional<Timed<RobotModeData>> robotMode() const;
  std::optional<Timed<JointData>> joints() const;
  std::optional<Timed<KinematicsInfo>> kinematics() const;
  // nullopt until the controller's version message came.
  std::optional<VersionMessage> version() const;
  // The key messages received since the last call, oldest first.
  std::vector<KeyMessage> takeKeyMessages();

  // Sends URScript text (a `def ... end` program or one-line statements); a '\n' is added when
  // the text does not end with one, as the controller runs nothing without it.
  NetResult sendScript(const std::string& program,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));

  bool lost() const { return lost_.load(); }
  std::string lostReason() const;
  std::uint64_t packagesReceived() const { return received_.load(); }
  std::uint64_t parseErrors() const { return parse_errors_.load(); }
  std::string lastParseError() const;

 private:
  void receiveLoop();
  // One whole package; throws ProtocolError when it does not parse.
  void take(const Bytes& package);
  void markLost(const std::string& why);

  std::chrono::milliseconds watchdog_;
  TcpConnection connection_;
  PrimaryStream stream_;

  mutable std::mutex mutex_;
  std::optional<Timed<RobotModeData>> mode_;
  std::optional<Timed<JointData>> joints_;
  std::optional<Timed<KinematicsInfo>> kinematics_;
  std::optional<VersionMessage> version_;
  std::vector<KeyMessage> keys_;
  std::string lost_reason_;
  std::string last_parse_error_;
  std::mutex send_mutex_;
  std::atomic<bool> connected_{false};
  std::atomic<bool> lost_{false};
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> parse_errors_{0};
  std::thread receiver_;
};

}  // namespace busboy
