#include "net/tcp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace busboy {
namespace {

sockaddr_in addressOf(const std::string& host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    throw std::invalid_argument("'" + host + "' is not an IPv4 address such as 192.168.1.10");
  }
  return a;
}

std::string reason() { return std::strerror(errno); }

// Waits for `events` on `fd`: 1 ready, 0 timed out, -1 error.
int waitFor(int fd, short events, std::chrono::milliseconds timeout) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (n < 0 && errno == EINTR) continue;
    return n < 0 ? -1 : n;
  }
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

}  // namespace

std::string_view toString(NetStatus status) {
  switch (status) {
    case NetStatus::Ok: return "ok";
    case NetStatus::Timeout: return "timeout";
    case NetStatus::Closed: return "closed";
    case NetStatus::Refused: return "refused";
    case NetStatus::Error: return "error";
  }
  return "?";
}

TcpConnection::TcpConnection(TcpConnection&& other) noexcept
    : fd_(other.fd_), peer_(std::move(other.peer_)) {
  other.fd_ = -1;
}

TcpConnection& TcpConnection::operator=(TcpConnection&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    peer_ = std::move(other.peer_);
    other.fd_ = -1;
  }
  return *this;
}

TcpConnection::~TcpConnection() { close(); }

void TcpConnection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Connected TcpConnection::connect(const std::string& host, std::uint16_t port,
                                 std::chrono::milliseconds timeout) {
  const sockaddr_in a = addressOf(host, port);
  const std::string peer = host + ":" + std::to_string(port);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0)
    return {TcpConnection{},
            NetResult{NetStatus::Error, peer + ": cannot make a socket: " + reason()}};
  setNonBlocking(fd);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  TcpConnection c(fd, peer);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 && errno != EINPROGRESS) {
    const NetStatus s = errno == ECONNREFUSED ? NetStatus::Refused : NetStatus::Error;
    return {TcpConnection{}, NetResult{s, peer + ": cannot connect: " + reason()}};
  }
  const int ready = waitFor(fd, POLLOUT, timeout);
  if (ready == 0)
    return {TcpConnection{},
            NetResult{NetStatus::Timeout,
                      peer + ": no answer within " + std::to_string(timeout.count()) + " ms"}};
  int error = 0;
  socklen_t len = sizeof error;
  ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len);
  if (ready < 0 || error != 0) {
    const NetStatus s = error == ECONNREFUSED ? NetStatus::Refused : NetStatus::Error;
    return {TcpConnection{},
            NetResult{s, peer + ": cannot connect: " + std::strerror(error != 0 ? error : errno)}};
  }
  return {std::move(c), NetResult{}};
}

NetResult TcpConnection::sendAll(std::span<const std::uint8_t> bytes,
                                 std::chrono::milliseconds timeout) {
  if (fd_ < 0) return {NetStatus::Closed, "not connected"};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      const NetStatus s =
          errno == EPIPE || errno == ECONNRESET ? NetStatus::Closed : NetStatus::Error;
      return {s, peer_ + ": cannot send: " + reason()};
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || waitFor(fd_, POLLOUT, left) == 0) {
      return {NetStatus::Timeout,
              peer_ + ": could not send within " + std::to_string(timeout.count()) + " ms"};
    }
  }
  return {};
}

NetResult TcpConnection::sendText(const std::string& text, std::chrono::milliseconds timeout) {
  return sendAll(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
                 timeout);
}

NetResult TcpConnection::receiveSome(std::vector<std::uint8_t>& into, std::size_t max_bytes,
                                     std::chrono::milliseconds timeout) {
  if (fd_ < 0) return {NetStatus::Closed, "not connected"};
  const int ready = waitFor(fd_, POLLIN, timeout);
  if (ready == 0)
    return {NetStatus::Timeout,
            peer_ + ": nothing received within " + std::to_string(timeout.count()) + " ms"};
  if (ready < 0) return {NetStatus::Error, peer_ + ": " + reason()};
  const std::size_t at = into.size();
  into.resize(at + max_bytes);
  const ssize_t n = ::recv(fd_, into.data() + at, max_bytes, 0);
  into.resize(at + (n > 0 ? static_cast<std::size_t>(n) : 0));
  if (n == 0) return {NetStatus::Closed, peer_ + ": the peer closed the connection"};
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
      return {NetStatus::Timeout, peer_ + ": nothing received"};
    return {errno == ECONNRESET ? NetStatus::Closed : NetStatus::Error,
            peer_ + ": cannot receive: " + reason()};
  }
  return {};
}

TcpListener::TcpListener(std::uint16_t port, const std::string& address) : address_(address) {
  const sockaddr_in a = addressOf(address, port);
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(address + ": cannot make a socket: " + reason());
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 8) != 0) {
    const std::string why = reason();
    ::close(fd_);
    throw std::runtime_error(address + ":" + std::to_string(port) + ": cannot listen: " + why);
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
  setNonBlocking(fd_);
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<TcpConnection> TcpListener::accept(std::chrono::milliseconds timeout) {
  if (waitFor(fd_, POLLIN, timeout) <= 0) return std::nullopt;
  sockaddr_in peer{};
  socklen_t len = sizeof peer;
  const int fd =
      ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) return std::nullopt;
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &peer.sin_addr, text, sizeof text);
  return TcpConnection(fd, std::string(text) + ":" + std::to_string(ntohs(peer.sin_port)));
}

}  // namespace busboy
