#include "primary/primary_client.h"

#include <algorithm>
#include <utility>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Key messages nobody takes must not grow without end; the oldest go first.
constexpr std::size_t kMaxKeyMessages = 1000;

}  // namespace

PrimaryClient::PrimaryClient(std::chrono::milliseconds watchdog) : watchdog_(watchdog) {}

PrimaryClient::~PrimaryClient() { disconnect(); }

NetResult PrimaryClient::connect(const std::string& host, std::uint16_t port,
                                 std::chrono::milliseconds timeout) {
  disconnect();
  auto [connection, result] = TcpConnection::connect(host, port, timeout);
  if (!result.ok()) return result;
  connection_ = std::move(connection);
  stream_ = PrimaryStream();
  {
    std::lock_guard lock(mutex_);
    mode_.reset();
    joints_.reset();
    kinematics_.reset();
    version_.reset();
    keys_.clear();
    lost_reason_.clear();
    last_parse_error_.clear();
  }
  received_ = 0;
  parse_errors_ = 0;
  lost_ = false;
  stopping_ = false;
  connected_ = true;
  receiver_ = std::thread([this] { receiveLoop(); });
  return {};
}

void PrimaryClient::disconnect() {
  stopping_ = true;
  if (receiver_.joinable()) receiver_.join();
  std::lock_guard lock(send_mutex_);
  connection_.close();
  connected_ = false;
}

void PrimaryClient::markLost(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (lost_) return;
    lost_reason_ = why;
  }
  lost_ = true;
}

std::string PrimaryClient::lostReason() const {
  std::lock_guard lock(mutex_);
  return lost_reason_;
}

std::string PrimaryClient::lastParseError() const {
  std::lock_guard lock(mutex_);
  return last_parse_error_;
}

void PrimaryClient::take(const Bytes& package) {
  const auto now = Clock::now();
  const std::uint8_t type = package[4];
  if (type == kPrimaryRobotState) {
    RobotState s = parseRobotState(package);
    std::lock_guard lock(mutex_);
    if (s.mode) mode_ = Timed<RobotModeData>{*s.mode, now};
    if (s.joints) joints_ = Timed<JointData>{*s.joints, now};
    if (s.kinematics) kinematics_ = Timed<KinematicsInfo>{*s.kinematics, now};
  } else if (type == kPrimaryRobotMessage) {
    const std::uint8_t message = robotMessageType(package);
    if (message == kPrimaryVersionMessage) {
      VersionMessage v = parseVersion(package);
      std::lock_guard lock(mutex_);
      version_ = std::move(v);
    } else if (message == kPrimaryKeyMessage) {
      KeyMessage k = parseKey(package);
      std::lock_guard lock(mutex_);
      if (keys_.size() >= kMaxKeyMessages) keys_.erase(keys_.begin());
      keys_.push_back(std::move(k));
    }
  }
  // Other packages (HMC, MODBUS_INFO, safety setup, PROGRAM_STATE, ...) busboy does not read.
}

void PrimaryClient::receiveLoop() {
  Clock::time_point last = Clock::now();
  while (!stopping_ && !lost_) {
    Bytes got;
    const NetResult r =
        connection_.receiveSome(got, 8192, std::min(watchdog_, std::chrono::milliseconds(50)));
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) {
      markLost(r.message);
      return;
    }
    stream_.feed(got);
    for (;;) {
      std::optional<Bytes> p;
      try {
        p = stream_.next();
      } catch (const ProtocolError& e) {
        markLost(connection_.peer() + ": " + e.what());
        return;
      }
      if (!p) break;
      last = Clock::now();
      ++received_;
      try {
        take(*p);
      } catch (const ProtocolError& e) {
        ++parse_errors_;
        std::lock_guard lock(mutex_);
        last_parse_error_ = connection_.peer() + ": " + e.what();
      }
    }
    if (Clock::now() - last > watchdog_) {
      markLost(connection_.peer() + ": no primary interface package for " +
               std::to_string(watchdog_.count()) + " ms (the controller sends its state at 10 Hz)");
      return;
    }
  }
}

std::optional<PrimaryClient::Timed<RobotModeData>> PrimaryClient::robotMode() const {
  std::lock_guard lock(mutex_);
  return mode_;
}

std::optional<PrimaryClient::Timed<JointData>> PrimaryClient::joints() const {
  std::lock_guard lock(mutex_);
  return joints_;
}

std::optional<PrimaryClient::Timed<KinematicsInfo>> PrimaryClient::kinematics() const {
  std::lock_guard lock(mutex_);
  return kinematics_;
}

std::optional<VersionMessage> PrimaryClient::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

std::vector<KeyMessage> PrimaryClient::takeKeyMessages() {
  std::lock_guard lock(mutex_);
  return std::exchange(keys_, {});
}

NetResult PrimaryClient::sendScript(const std::string& program, std::chrono::milliseconds timeout) {
  std::lock_guard lock(send_mutex_);
  if (!connected_) return {NetStatus::Closed, "primary interface: not connected"};
  if (lost_) return {NetStatus::Closed, lostReason()};
  if (!program.empty() && program.back() == '\n') return connection_.sendText(program, timeout);
  return connection_.sendText(program + '\n', timeout);
}

}  // namespace busboy
