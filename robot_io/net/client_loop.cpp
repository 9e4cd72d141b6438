#include "net/client_loop.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>
#include <utility>

namespace busboy {

ClientLoop::ClientLoop(std::uint16_t port, const std::string& address, Serve serve,
                       int max_sessions)
    : listener_(port, address),
      serve_(std::move(serve)),
      max_sessions_(std::max(1, max_sessions)),
      thread_([this] { run(); }) {}

ClientLoop::~ClientLoop() {
  stopping_ = true;
  thread_.join();
}

void ClientLoop::session(TcpConnection& client) {
  try {
    serve_(client);
  } catch (const std::exception&) {
    // A callback's failure or a client's garbage ends this session, never the server.
  }
}

void ClientLoop::run() {
  while (!stopping_) {
    // Sessions that ended are joined; at the limit, no one new is accepted until one ends.
    for (auto it = sessions_.begin(); it != sessions_.end();) {
      if (it->done->load()) {
        it->thread.join();
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
    if (static_cast<int>(sessions_.size()) >= max_sessions_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    // A short accept timeout: the destructor is never kept waiting long.
    std::optional<TcpConnection> client = listener_.accept(std::chrono::milliseconds(50));
    if (!client) continue;
    if (sessions_.empty()) drop_ = false;  // a drop asked for earlier clients is not this one's
    ++clients_;
    if (max_sessions_ == 1) {
      session(*client);
      continue;
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    sessions_.push_back(
        Session{std::thread([this, done, c = std::make_shared<TcpConnection>(std::move(*client))] {
                  session(*c);
                  *done = true;
                }),
                done});
  }
  for (Session& s : sessions_) s.thread.join();
}

}  // namespace busboy
