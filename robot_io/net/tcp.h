// TCP on plain POSIX sockets, every call bounded by a timeout: the connections to a UR controller
// (RTDE 30004, primary 30001/30002, dashboard 29999, the gripper's URCap 63352) and the listeners
// of the emulator. A listener binds 127.0.0.1 unless told otherwise, and port 0 takes a free one,
// so tests never clash and never listen beyond loopback.
//
// Results, not exceptions, for what the network does (a timeout, a reset, a refused connection):
// those are runtime faults a driver turns into device status; a bad address from the user is an
// exception naming it.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace busboy {

enum class NetStatus { Ok, Timeout, Closed, Refused, Error };
std::string_view toString(NetStatus status);

struct NetResult {
  NetStatus status = NetStatus::Ok;
  std::string message;  // what failed, with the peer and the system's reason
  bool ok() const { return status == NetStatus::Ok; }
};

struct Connected;

class TcpConnection {
 public:
  TcpConnection() = default;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;
  TcpConnection(TcpConnection&& other) noexcept;
  TcpConnection& operator=(TcpConnection&& other) noexcept;
  ~TcpConnection();

  // `host`: a dotted IPv4 address ("127.0.0.1", "192.168.1.10"); throws std::invalid_argument
  // naming it otherwise. Nagle is off: the protocols send small packages that must go at once.
  static Connected connect(const std::string& host, std::uint16_t port,
                           std::chrono::milliseconds timeout);

  bool isOpen() const { return fd_ >= 0; }
  // Sends every byte, or says why not within `timeout`.
  NetResult sendAll(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout);
  NetResult sendText(const std::string& text, std::chrono::milliseconds timeout);
  // Appends what arrives (at most `max_bytes`) to `into`; Timeout when nothing came in time,
  // Closed when the peer closed.
  NetResult receiveSome(std::vector<std::uint8_t>& into, std::size_t max_bytes,
                        std::chrono::milliseconds timeout);
  void close();
  const std::string& peer() const { return peer_; }

 private:
  TcpConnection(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}
  friend class TcpListener;

  int fd_ = -1;
  std::string peer_;  // "127.0.0.1:30004", for messages
};

// What connect() gives: the connection (open only when result is Ok) and how it went.
struct Connected {
  TcpConnection connection;
  NetResult result;
};

class TcpListener {
 public:
  // Binds `address:port` (port 0: a free one) and listens; throws std::runtime_error naming the
  // address and the reason when it cannot.
  explicit TcpListener(std::uint16_t port, const std::string& address = "127.0.0.1");
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  TcpListener(TcpListener&&) = delete;
  TcpListener& operator=(TcpListener&&) = delete;
  ~TcpListener();

  std::uint16_t port() const { return port_; }
  const std::string& address() const { return address_; }
  // A connection, or nullopt when none came within `timeout`.
  std::optional<TcpConnection> accept(std::chrono::milliseconds timeout);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::string address_;
};

}  // namespace busboy
