// The RTDE client (port 30004, protocol version 2): negotiates the version, reads the
// controller's version, sets up the output recipe at the controller's rate (125 Hz on a CB3,
// 500 Hz on an e-Series, unless asked for less) and the input recipe, starts, and then keeps the
// newest data package on a receive thread of its own. A watchdog declares the connection lost
// when no package came for a few periods; the client never reconnects by itself.
//
// Threading: connect() and disconnect() from one thread; latest(), send(), lost(), takeMessages()
// and the counters from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "net/tcp.h"
#include "rtde/rtde_control.h"
#include "rtde/rtde_data_package.h"
#include "rtde/rtde_text_message.h"

namespace busboy {

struct RtdeClientOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 30004;
  double frequency = 0.0;  // Hz; 0: the controller's rate
  std::vector<std::string> outputs;
  std::vector<std::string> inputs;          // empty: no input recipe
  std::chrono::milliseconds timeout{1000};  // for each reply of the handshake
  // The watchdog: lost after this many periods without data, but never sooner than the floor (a
  // loaded 2-core machine can miss a few 2 ms periods without anything being wrong).
  int watchdog_periods = 5;
  std::chrono::milliseconds watchdog_floor{100};
};

class RtdeClient {
 public:
  explicit RtdeClient(RtdeClientOptions options);
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;
  RtdeClient(RtdeClient&&) = delete;
  RtdeClient& operator=(RtdeClient&&) = delete;
  ~RtdeClient();  // disconnects

  // The handshake and start; the result says what failed (the controller refused version 2, an
  // output it does not know, no reply in time, ...).
  NetResult connect();
  void disconnect();

  const RtdeGetUrControlVersionReply& controllerVersion() const { return version_; }
  double frequency() const { return frequency_; }
  RtdeRecipePtr outputRecipe() const { return output_; }
  RtdeRecipePtr inputRecipe() const { return input_; }

  // The newest data package and when it came; nullopt before the first.
  struct Received {
    RtdeDataPackage package;
    std::chrono::steady_clock::time_point at;
  };
  std::optional<Received> latest() const;
  // Sends an input data package of the input recipe.
  NetResult send(const RtdeDataPackage& inputs);
  // True once data stopped for the watchdog's periods, or the connection closed or broke.
  bool lost() const { return lost_.load(); }
  std::string lostReason() const;
  std::uint64_t packagesReceived() const { return received_.load(); }
  // The controller's text messages since the last call.
  std::vector<RtdeTextMessage> takeMessages();

 private:
  // Version, controller version, setups and start; the connection is open.
  NetResult handshake();
  // The next package of `type`, answering nothing else meanwhile (text messages are kept).
  std::optional<Bytes> await(RtdePackageType type, NetResult& failed);
  NetResult request(const Bytes& package, RtdePackageType reply, Bytes& got);
  void receiveLoop();
  void markLost(const std::string& why);

  RtdeClientOptions options_;
  TcpConnection connection_;
  std::unique_ptr<class RtdeStreamReader> reader_;
  RtdeGetUrControlVersionReply version_;
  double frequency_ = 0.0;
  RtdeRecipePtr output_;
  RtdeRecipePtr input_;

  mutable std::mutex mutex_;
  std::optional<Received> latest_;
  std::vector<RtdeTextMessage> messages_;
  std::string lost_reason_;
  std::mutex send_mutex_;
  std::atomic<bool> lost_{false};
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> received_{0};
  std::thread receiver_;
};

}  // namespace busboy
