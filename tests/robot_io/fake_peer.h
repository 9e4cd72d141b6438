// Shared by the client tests: a peer on a free loopback port that accepts one client and runs a
// script on it -- a controller or server the emulator would never be (silent, garbled, out of
// step) -- and the script's way to keep the connection open.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <thread>
#include <utility>

#include "net/tcp.h"

namespace busboy::test {

// Accepts one client (within 5 s) and runs `script` on it; the script must return soon once
// `stop` is set, which the destructor does before it joins.
class FakePeer {
 public:
  using Script = std::function<void(TcpConnection&, const std::atomic<bool>& stop)>;
  explicit FakePeer(Script script)
      : thread_([this, s = std::move(script)] {
          if (std::optional<TcpConnection> c = listener_.accept(std::chrono::seconds(5)))
            s(*c, stop_);
        }) {}
  FakePeer(const FakePeer&) = delete;
  FakePeer& operator=(const FakePeer&) = delete;
  FakePeer(FakePeer&&) = delete;
  FakePeer& operator=(FakePeer&&) = delete;
  ~FakePeer() {
    stop_ = true;
    thread_.join();
  }
  std::uint16_t port() const { return listener_.port(); }

 private:
  TcpListener listener_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: started once the listener is bound
};

// Keeps the connection open until told to stop (at most 5 s).
inline void holdOpen(const std::atomic<bool>& stop) {
  for (int i = 0; i < 500 && !stop; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace busboy::test
