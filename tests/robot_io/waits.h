// Shared by the loopback tests: a bounded wait for what another thread does (a client's receive
// thread, an emulator's server), so no test hangs and none sleeps longer than it must.
#pragma once

#include <chrono>
#include <thread>

namespace busboy::test {

// Waits (at most `limit`, looking every 10 ms) until `done` holds.
template <typename F>
bool eventually(F&& done, std::chrono::milliseconds limit = std::chrono::seconds(5)) {
  constexpr auto kStep = std::chrono::milliseconds(10);
  for (auto waited = std::chrono::milliseconds(0); waited < limit; waited += kStep) {
    if (done()) return true;
    std::this_thread::sleep_for(kStep);
  }
  return done();
}

}  // namespace busboy::test
