#include "dashboard/dashboard_client.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

NetResult notConnected() { return {NetStatus::Closed, "dashboard: not connected"}; }

}  // namespace

DashboardClient::DashboardClient(std::chrono::milliseconds reply_timeout)
    : reply_timeout_(reply_timeout) {}

DashboardClient::~DashboardClient() { disconnect(); }

NetResult DashboardClient::connect(const std::string& host, std::uint16_t port,
                                   std::chrono::milliseconds timeout) {
  std::lock_guard lock(mutex_);
  connection_.close();
  buffer_.clear();
  owed_ = 0;
  auto [connection, result] = TcpConnection::connect(host, port, timeout);
  if (!result.ok()) return result;
  connection_ = std::move(connection);
  std::string welcome;
  if (NetResult r = readLine(welcome, timeout); !r.ok()) {
    connection_.close();
    return {r.status, r.message + " (waiting for the dashboard's welcome line)"};
  }
  try {
    parseWelcome(welcome);
  } catch (const ProtocolError& e) {
    const std::string peer = connection_.peer();
    connection_.close();
    return {NetStatus::Error, peer + ": not a dashboard server: " + e.what()};
  }
  return {};
}

void DashboardClient::disconnect() {
  std::lock_guard lock(mutex_);
  connection_.close();
  buffer_.clear();
  owed_ = 0;
}

bool DashboardClient::connected() const {
  std::lock_guard lock(mutex_);
  return connection_.isOpen();
}

void DashboardClient::setReplyTimeout(std::chrono::milliseconds timeout) {
  std::lock_guard lock(mutex_);
  reply_timeout_ = timeout;
}

std::chrono::milliseconds DashboardClient::replyTimeout() const {
  std::lock_guard lock(mutex_);
  return reply_timeout_;
}

NetResult DashboardClient::readLine(std::string& line, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (const auto end = buffer_.find('\n'); end != std::string::npos) {
      line = trimmed(buffer_.substr(0, end));
      buffer_.erase(0, end + 1);
      return {};
    }
    if (buffer_.size() > kDashboardMaxLine) {
      const std::string peer = connection_.peer();
      connection_.close();
      return {NetStatus::Error, peer + ": a dashboard line longer than " +
                                    std::to_string(kDashboardMaxLine) + " bytes"};
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      return {NetStatus::Timeout, connection_.peer() + ": no dashboard reply within " +
                                      std::to_string(timeout.count()) + " ms"};
    }
    std::vector<std::uint8_t> got;
    const NetResult r = connection_.receiveSome(got, 1024, left);
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) {
      connection_.close();  // broken: every later call says so instead of waiting
      return r;
    }
    buffer_.append(got.begin(), got.end());
  }
}

NetResult DashboardClient::exchange(const std::string& request_line, std::string& reply) {
  if (!connection_.isOpen()) return notConnected();
  const auto deadline = Clock::now() + reply_timeout_;
  if (NetResult sent = connection_.sendText(request_line, reply_timeout_); !sent.ok()) {
    if (sent.status != NetStatus::Timeout) connection_.close();
    return sent;
  }
  const std::string command = trimmed(request_line.substr(0, request_line.find('\n')));
  // First the late replies to requests that timed out, then this one's, all within its timeout.
  for (;;) {
    const auto left =
        std::max(std::chrono::milliseconds(0),
                 std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
    std::string line;
    if (NetResult r = readLine(line, left); !r.ok()) {
      if (r.status == NetStatus::Timeout) {
        ++owed_;
        r.message = connection_.peer() + ": no reply to dashboard '" + command + "' within " +
                    std::to_string(reply_timeout_.count()) + " ms";
      }
      return r;
    }
    if (owed_ > 0) {
      --owed_;
      continue;
    }
    reply = std::move(line);
    return {};
  }
}

DashboardAction DashboardClient::action(const DashboardRequest& request) {
  const std::string line = formatRequest(request);  // throws for bad input from the caller
  std::lock_guard lock(mutex_);
  DashboardAction out;
  out.net = exchange(line, out.reply);
  if (!out.net.ok()) return out;
  try {
    out.value = parseActionReply(request, out.reply);
  } catch (const ProtocolError& e) {
    out.net = {NetStatus::Error, connection_.peer() + ": " + e.what()};
  }
  if (request.command == DashboardCommand::Quit && out.done()) {
    connection_.close();
    buffer_.clear();
  }
  return out;
}

template <typename T, typename Parse>
DashboardResult<T> DashboardClient::query(DashboardCommand command, Parse parse) {
  const std::string line = formatRequest(command);
  std::lock_guard lock(mutex_);
  DashboardResult<T> out;
  out.net = exchange(line, out.reply);
  if (!out.net.ok()) return out;
  try {
    out.value = parse(out.reply);
  } catch (const ProtocolError& e) {
    out.net = {NetStatus::Error, connection_.peer() + ": " + e.what()};
  }
  return out;
}

DashboardAction DashboardClient::powerOn() { return action({DashboardCommand::PowerOn, {}}); }
DashboardAction DashboardClient::powerOff() { return action({DashboardCommand::PowerOff, {}}); }
DashboardAction DashboardClient::brakeRelease() {
  return action({DashboardCommand::BrakeRelease, {}});
}
DashboardAction DashboardClient::play() { return action({DashboardCommand::Play, {}}); }
DashboardAction DashboardClient::pause() { return action({DashboardCommand::Pause, {}}); }
DashboardAction DashboardClient::stop() { return action({DashboardCommand::Stop, {}}); }
DashboardAction DashboardClient::load(const std::string& program) {
  return action({DashboardCommand::Load, program});
}
DashboardAction DashboardClient::unlockProtectiveStop() {
  return action({DashboardCommand::UnlockProtectiveStop, {}});
}
DashboardAction DashboardClient::closeSafetyPopup() {
  return action({DashboardCommand::CloseSafetyPopup, {}});
}
DashboardAction DashboardClient::closePopup() { return action({DashboardCommand::ClosePopup, {}}); }
DashboardAction DashboardClient::quit() { return action({DashboardCommand::Quit, {}}); }

DashboardResult<UrRobotMode> DashboardClient::robotMode() {
  return query<UrRobotMode>(DashboardCommand::RobotMode,
                            [](const std::string& r) { return parseRobotModeReply(r); });
}

DashboardResult<UrSafetyMode> DashboardClient::safetyMode() {
  return query<UrSafetyMode>(DashboardCommand::SafetyMode,
                             [](const std::string& r) { return parseSafetyModeReply(r); });
}

DashboardResult<UrSafetyMode> DashboardClient::safetyStatus() {
  return query<UrSafetyMode>(DashboardCommand::SafetyStatus,
                             [](const std::string& r) { return parseSafetyStatusReply(r); });
}

DashboardResult<DashboardProgramState> DashboardClient::programState() {
  return query<DashboardProgramState>(DashboardCommand::ProgramState, [](const std::string& r) {
    return parseProgramStateReply(r);
  });
}

DashboardResult<bool> DashboardClient::running() {
  return query<bool>(DashboardCommand::Running,
                     [](const std::string& r) { return parseRunningReply(r); });
}

DashboardResult<bool> DashboardClient::isInRemoteControl() {
  return query<bool>(DashboardCommand::IsInRemoteControl,
                     [](const std::string& r) { return parseRemoteControlReply(r); });
}

DashboardResult<PolyscopeVersion> DashboardClient::polyscopeVersion() {
  return query<PolyscopeVersion>(DashboardCommand::PolyscopeVersion, [](const std::string& r) {
    return parsePolyscopeVersionReply(r);
  });
}

DashboardResult<std::optional<std::string>> DashboardClient::loadedProgram() {
  return query<std::optional<std::string>>(
      DashboardCommand::GetLoadedProgram,
      [](const std::string& r) { return parseLoadedProgramReply(r); });
}

DashboardResult<std::string> DashboardClient::send(const std::string& line) {
  std::string request = line;
  if (request.empty() || request.back() != '\n') request += '\n';
  if (request.find('\n') != request.size() - 1) {
    throw std::invalid_argument("dashboard: the raw line '" + line +
                                "' holds a line break; send one command per call");
  }
  std::lock_guard lock(mutex_);
  DashboardResult<std::string> out;
  out.net = exchange(request, out.reply);
  if (out.net.ok()) out.value = out.reply;
  return out;
}

}  // namespace busboy
