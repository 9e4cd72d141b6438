#include "emulator/dashboard_server.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

}  // namespace

DashboardServer::DashboardServer(Options options, DashboardCallbacks callbacks)
    : options_(std::move(options)),
      callbacks_(std::move(callbacks)),
      loop_(
          options_.port, options_.address, [this](TcpConnection& client) { serve(client); },
          kDashboardSessions) {}

bool DashboardServer::waitLatency() {
  const auto until = Clock::now() + std::chrono::milliseconds(latency_ms_.load());
  while (Clock::now() < until) {
    if (loop_.sessionOver()) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(10ms, until - Clock::now()));
  }
  return !loop_.sessionOver();
}

std::string DashboardServer::answer(std::string_view line, bool& close_after) {
  const std::optional<DashboardRequest> request = parseRequest(line);
  if (!request) {
    if (callbacks_.extra) {
      if (std::optional<std::string> reply = callbacks_.extra(line)) {
        // One reply is one line with a single '\n', whatever the callback wrote.
        while (!reply->empty() && (reply->back() == '\n' || reply->back() == '\r'))
          reply->pop_back();
        return *reply + '\n';
      }
    }
    return unknownCommandReply(line);
  }
  const DashboardView view = callbacks_.view ? callbacks_.view() : DashboardView{};
  if (!isAction(request->command)) return formatReply(*request, view);
  if (request->command == DashboardCommand::Quit) {
    close_after = true;
    return formatReply(*request, view);
  }
  const DashboardOutcome outcome =
      callbacks_.act ? callbacks_.act(*request) : DashboardOutcome::Done;
  return formatReply(*request, view, outcome);
}

void DashboardServer::serve(TcpConnection& client) {
  if (!client.sendText(options_.welcome + '\n', 1000ms).ok()) return;
  std::string buffer;
  while (!loop_.sessionOver()) {
    std::vector<std::uint8_t> got;
    const NetResult r = client.receiveSome(got, 1024, 20ms);
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) return;
    buffer.append(got.begin(), got.end());
    // Every whole line received so far, in order; bounded by what arrived.
    for (auto end = buffer.find('\n'); end != std::string::npos; end = buffer.find('\n')) {
      std::string line = buffer.substr(0, end);
      buffer.erase(0, end + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();  // a client ending lines "\r\n"
      bool close_after = false;
      const std::string reply = answer(line, close_after);
      if (!waitLatency()) return;
      if (!client.sendText(reply, 1000ms).ok()) return;
      ++answered_;
      if (close_after) return;
    }
    if (buffer.size() > kDashboardMaxLine) return;
  }
}

}  // namespace busboy
