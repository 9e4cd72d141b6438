// The dashboard server's client (port 29999): connects, checks the welcome line, then sends one
// request line per call and reads one reply line, each within the reply timeout (2 s unless
// told otherwise). Every call comes back as a result, never as an exception: what the network
// did (a timeout, a closed connection) in `net`, and a reply that is none of the command's known
// answers as NetStatus::Error carrying the ProtocolError's text (which names the command and
// the reply). Only bad input from the caller throws (std::invalid_argument: load() without a
// program, a line break inside a program or a raw line).
//
// SAFETY RULE: unlockProtectiveStop() and closeSafetyPopup() clear a protective stop the
// operator must have inspected first (ur-robotiq-protocols.md section 7). They are only ever
// called on the operator's Acknowledge -- the arm driver does that; nothing in this client
// calls them by itself, retries them, or calls them as part of another command.
//
// A reply that comes after its call timed out is still owed by the server, which answers in
// order: the client discards that many lines before reading the next call's reply, so a slow
// network never shifts every later answer by one. The client never reconnects by itself; after
// the connection closed or broke every call says so until connect() is called again.
//
// Threading: every method may be called from any thread; one mutex serializes the calls, so
// each request is followed by its own reply.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "dashboard/dashboard_protocol.h"
#include "net/tcp.h"

namespace busboy {

inline constexpr std::uint16_t kDashboardPort = 29999;

// One call's result: `value` holds the parsed reply exactly when `net` is Ok.
template <typename T>
struct DashboardResult {
  NetResult net;
  std::optional<T> value;
  std::string reply;  // the reply line as received, right-trimmed (empty when none came)
  bool ok() const { return net.ok(); }
};

// An action command's result; done() when the reply was the command's success answer.
struct DashboardAction : DashboardResult<DashboardActionReply> {
  bool done() const { return ok() && value && value->done(); }
};

class DashboardClient {
 public:
  explicit DashboardClient(
      std::chrono::milliseconds reply_timeout = std::chrono::milliseconds(2000));
  DashboardClient(const DashboardClient&) = delete;
  DashboardClient& operator=(const DashboardClient&) = delete;
  DashboardClient(DashboardClient&&) = delete;
  DashboardClient& operator=(DashboardClient&&) = delete;
  ~DashboardClient();  // closes the connection without sending quit

  // Connects and reads the welcome line within `timeout` (URCL allows 10 s). A connection whose
  // first line is not the dashboard's welcome is closed and refused (Error naming the peer and
  // the line). `host` as TcpConnection::connect takes it (dotted IPv4).
  NetResult connect(const std::string& host, std::uint16_t port = kDashboardPort,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));
  void disconnect();
  bool connected() const;
  void setReplyTimeout(std::chrono::milliseconds timeout);
  std::chrono::milliseconds replyTimeout() const;

  // ---- actions: the reply's outcome (Done, Failed, NotInRemoteControl, ...) ----
  DashboardAction powerOn();
  DashboardAction powerOff();
  DashboardAction brakeRelease();
  DashboardAction play();
  DashboardAction pause();
  DashboardAction stop();
  // `program`: the .urp path on the controller ("/programs/busboy.urp").
  DashboardAction load(const std::string& program);
  // Operator's Acknowledge only (see the safety rule above). TooSoonAfterStop within 5 s of
  // the stop.
  DashboardAction unlockProtectiveStop();
  DashboardAction closeSafetyPopup();
  DashboardAction closePopup();
  // "Disconnected"; the server then closes, and so does the client.
  DashboardAction quit();

  // ---- queries ----
  DashboardResult<UrRobotMode> robotMode();
  DashboardResult<UrSafetyMode> safetyMode();    // "safetymode", CB3 and e-Series
  DashboardResult<UrSafetyMode> safetyStatus();  // "safetystatus", e-Series 5.4 on
  DashboardResult<DashboardProgramState> programState();
  DashboardResult<bool> running();
  DashboardResult<bool> isInRemoteControl();  // e-Series 5.6 on
  DashboardResult<PolyscopeVersion> polyscopeVersion();
  // nullopt inside the value for "No program loaded".
  DashboardResult<std::optional<std::string>> loadedProgram();

  // Any other command: sends `line` (a '\n' is added when missing) and gives back the reply
  // line unparsed in `value`.
  DashboardResult<std::string> send(const std::string& line);

 private:
  // Sends `request_line` and reads one reply line; the mutex is held.
  NetResult exchange(const std::string& request_line, std::string& reply);
  // The next line (without '\n') within `timeout`; the mutex is held.
  NetResult readLine(std::string& line, std::chrono::milliseconds timeout);
  DashboardAction action(const DashboardRequest& request);
  template <typename T, typename Parse>
  DashboardResult<T> query(DashboardCommand command, Parse parse);

  mutable std::mutex mutex_;
  TcpConnection connection_;
  std::string buffer_;  // bytes received after the last whole line
  int owed_ = 0;        // replies to timed-out requests still to come, to discard
  std::chrono::milliseconds reply_timeout_;
};

}  // namespace busboy
