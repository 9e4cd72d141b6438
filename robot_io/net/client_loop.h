// The accept loop of the emulator's servers (dashboard, primary, RTDE, the gripper's URCap
// socket): a thread of its own that owns the listener, accepts with a short timeout until the
// loop stops, and serves each client with the owner's callback -- one client at a time (the next
// accepted when the previous session ended), or up to `max_sessions` at once, each on a thread
// of its own (a controller's dashboard takes several clients: the console and an operator's
// terminal). A std::exception out of the callback (an owner's callback failing, a client's
// garbage) ends that session only, never the server.
//
// The owner declares its ClientLoop last, so the thread starts after and is joined before the
// members its callback uses.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "net/tcp.h"

namespace busboy {

class ClientLoop {
 public:
  using Serve = std::function<void(TcpConnection& client)>;

  // Binds at once (std::runtime_error naming the address when it cannot), then accepts.
  ClientLoop(std::uint16_t port, const std::string& address, Serve serve, int max_sessions = 1);
  ClientLoop(const ClientLoop&) = delete;
  ClientLoop& operator=(const ClientLoop&) = delete;
  ClientLoop(ClientLoop&&) = delete;
  ClientLoop& operator=(ClientLoop&&) = delete;
  ~ClientLoop();  // stops and joins: within about 50 ms once the callback has returned

  std::uint16_t port() const { return listener_.port(); }
  // Asks the current sessions to end (a pulled cable); the callback sees it in sessionOver().
  // Cleared before the next client is counted, so a client seen counted can be dropped.
  void dropClient() { drop_ = true; }
  // Whether the callback should return now: the loop is stopping or the client was dropped.
  bool sessionOver() const { return stopping_ || drop_; }
  std::uint64_t clientsServed() const { return clients_.load(); }

 private:
  void run();
  void session(TcpConnection& client);

  struct Session {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };

  TcpListener listener_;
  Serve serve_;
  int max_sessions_;
  std::vector<Session> sessions_;  // the loop thread's only
  std::atomic<bool> stopping_{false};
  std::atomic<bool> drop_{false};
  std::atomic<std::uint64_t> clients_{0};
  std::thread thread_;  // last: started once the rest is set up
};

}  // namespace busboy
