#include "rtde/rtde_client.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "rtde/rtde_setup.h"
#include "rtde/rtde_stream_reader.h"

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

NetResult failure(NetStatus status, std::string message) { return {status, std::move(message)}; }

}  // namespace

RtdeClient::RtdeClient(RtdeClientOptions options)
    : options_(std::move(options)), reader_(std::make_unique<RtdeStreamReader>()) {}

RtdeClient::~RtdeClient() { disconnect(); }

std::optional<Bytes> RtdeClient::await(RtdePackageType type, NetResult& failed) {
  const auto deadline = Clock::now() + options_.timeout;
  for (;;) {
    while (std::optional<Bytes> p = reader_->next()) {
      if ((*p)[2] == static_cast<std::uint8_t>(type)) return p;
      if ((*p)[2] == static_cast<std::uint8_t>(RtdePackageType::TextMessage)) {
        std::lock_guard lock(mutex_);
        messages_.push_back(RtdeTextMessage::parse(*p));
      }
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      failed =
          failure(NetStatus::Timeout,
                  connection_.peer() + ": no " + rtdeTypeName(static_cast<std::uint8_t>(type)) +
                      " reply within " + std::to_string(options_.timeout.count()) + " ms");
      return std::nullopt;
    }
    Bytes got;
    const NetResult r = connection_.receiveSome(got, 4096, left);
    if (r.status != NetStatus::Ok && r.status != NetStatus::Timeout) {
      failed = r;
      return std::nullopt;
    }
    reader_->feed(got);
  }
}

NetResult RtdeClient::request(const Bytes& package, RtdePackageType reply, Bytes& got) {
  if (NetResult sent = connection_.sendAll(package, options_.timeout); !sent.ok()) return sent;
  NetResult failed;
  std::optional<Bytes> p = await(reply, failed);
  if (!p) return failed;
  got = std::move(*p);
  return {};
}

NetResult RtdeClient::connect() {
  if (options_.outputs.empty())
    throw std::invalid_argument("RTDE client: no output fields asked for");
  auto [connection, result] =
      TcpConnection::connect(options_.host, options_.port, options_.timeout);
  if (!result.ok()) return result;
  connection_ = std::move(connection);
  reader_->reset();
  lost_ = false;
  if (NetResult r = handshake(); !r.ok()) {
    connection_.close();
    return r;
  }
  stopping_ = false;
  receiver_ = std::thread([this] { receiveLoop(); });
  return {};
}

NetResult RtdeClient::handshake() {
  try {
    Bytes got;
    if (NetResult r = request(RtdeRequestProtocolVersion{2}.serialize(),
                              RtdePackageType::RequestProtocolVersion, got);
        !r.ok())
      return r;
    if (!RtdeRequestProtocolVersionReply::parse(got).accepted) {
      return failure(NetStatus::Error,
                     connection_.peer() + ": the controller refused RTDE protocol version 2");
    }
    if (NetResult r = request(RtdeGetUrControlVersion{}.serialize(),
                              RtdePackageType::GetUrControlVersion, got);
        !r.ok())
      return r;
    version_ = RtdeGetUrControlVersionReply::parse(got);
    const double rate = version_.major < 5 ? 125.0 : 500.0;
    frequency_ = options_.frequency > 0.0 ? options_.frequency : rate;
    if (frequency_ > rate) {
      return failure(NetStatus::Error, connection_.peer() + ": " + std::to_string(frequency_) +
                                           " Hz asked for, the controller runs at " +
                                           std::to_string(rate) + " Hz");
    }
    if (NetResult r = request(RtdeSetupOutputs{frequency_, options_.outputs}.serialize(),
                              RtdePackageType::SetupOutputs, got);
        !r.ok())
      return r;
    output_ = RtdeSetupOutputsReply::parse(got).recipeFor(options_.outputs);
    if (!options_.inputs.empty()) {
      if (NetResult r = request(RtdeSetupInputs{options_.inputs}.serialize(),
                                RtdePackageType::SetupInputs, got);
          !r.ok())
        return r;
      input_ = RtdeSetupInputsReply::parse(got).recipeFor(options_.inputs);
    }
    if (NetResult r = request(RtdeStart{}.serialize(), RtdePackageType::Start, got); !r.ok())
      return r;
    if (!RtdeStartReply::parse(got).accepted)
      return failure(NetStatus::Error, connection_.peer() + ": the controller refused to start");
  } catch (const ProtocolError& e) {
    return failure(NetStatus::Error, connection_.peer() + ": " + e.what());
  }
  return {};
}

void RtdeClient::disconnect() {
  stopping_ = true;
  if (receiver_.joinable()) receiver_.join();
  if (connection_.isOpen() && !lost_) {
    std::lock_guard lock(send_mutex_);
    (void)connection_.sendAll(RtdePause{}.serialize(), 200ms);
  }
  connection_.close();
}

void RtdeClient::markLost(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (lost_) return;
    lost_reason_ = why;
  }
  lost_ = true;
}

std::string RtdeClient::lostReason() const {
  std::lock_guard lock(mutex_);
  return lost_reason_;
}

void RtdeClient::receiveLoop() {
  const auto period = std::chrono::duration<double>(1.0 / frequency_);
  const auto patience = std::max(
      std::chrono::duration_cast<std::chrono::milliseconds>(period * options_.watchdog_periods),
      options_.watchdog_floor);
  Clock::time_point last = Clock::now();
  while (!stopping_ && !lost_) {
    Bytes got;
    const NetResult r = connection_.receiveSome(got, 8192, std::min(patience, 50ms));
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) {
      markLost(r.message);
      return;
    }
    try {
      reader_->feed(got);
      while (std::optional<Bytes> p = reader_->next()) {
        if ((*p)[2] == static_cast<std::uint8_t>(RtdePackageType::DataPackage)) {
          Received in{RtdeDataPackage::parse(*p, output_), Clock::now()};
          last = in.at;
          ++received_;
          std::lock_guard lock(mutex_);
          latest_ = std::move(in);
        } else if ((*p)[2] == static_cast<std::uint8_t>(RtdePackageType::TextMessage)) {
          std::lock_guard lock(mutex_);
          messages_.push_back(RtdeTextMessage::parse(*p));
        }
      }
    } catch (const ProtocolError& e) {
      markLost(connection_.peer() + ": " + e.what());
      return;
    }
    if (Clock::now() - last > patience) {
      markLost(connection_.peer() + ": no RTDE data for " + std::to_string(patience.count()) +
               " ms (at least " + std::to_string(options_.watchdog_periods) + " periods)");
      return;
    }
  }
}

std::optional<RtdeClient::Received> RtdeClient::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

NetResult RtdeClient::send(const RtdeDataPackage& inputs) {
  if (!input_ || inputs.recipe().id() != input_->id()) {
    return failure(NetStatus::Error,
                   "RTDE client: an input package of another recipe than the one set up");
  }
  if (lost_) return failure(NetStatus::Closed, lostReason());
  std::lock_guard lock(send_mutex_);
  return connection_.sendAll(inputs.serialize(), options_.timeout);
}

std::vector<RtdeTextMessage> RtdeClient::takeMessages() {
  std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

}  // namespace busboy
