#include "emulator/primary_server.h"

#include <algorithm>
#include <deque>
#include <utility>

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Far more than any program busboy sends; text beyond it without its `end` is not a program.
constexpr std::size_t kMaxProgram = 1 << 20;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string_view firstWord(std::string_view s) {
  const auto end = s.find_first_of(" \t(:");
  return end == std::string_view::npos ? s : s.substr(0, end);
}

// A line opening a block that a later `end` closes: "def f():", "if x > 1:", "thread t():".
bool opensBlock(std::string_view line, bool top_level) {
  const std::string_view code = trim(line.substr(0, line.find('#')));  // a trailing comment aside
  if (code.empty() || code.back() != ':') return false;
  const std::string_view word = firstWord(code);
  if (top_level) return word == "def" || word == "sec";
  return word == "def" || word == "sec" || word == "thread" || word == "if" || word == "while" ||
         word == "for";
}

}  // namespace

std::vector<std::string> UrScriptSplitter::feed(std::string_view text) {
  std::vector<std::string> done;
  for (const char c : text) {
    if (c != '\n') {
      line_ += c;
      if (pending() > kMaxProgram) {
        line_.clear();
        program_.clear();
        depth_ = 0;
        throw ProtocolError("URScript: more than " + std::to_string(kMaxProgram) +
                            " bytes without a complete program");
      }
      continue;
    }
    const std::string line = std::exchange(line_, {}) + '\n';
    const std::string_view code = trim(std::string_view(line).substr(0, line.size() - 1));
    if (depth_ == 0) {
      if (code.empty() || code.front() == '#') continue;  // nothing to run
      if (opensBlock(code, true)) {
        program_ = line;
        depth_ = 1;
      } else {
        done.push_back(line);  // a one-liner
      }
      continue;
    }
    program_ += line;
    if (opensBlock(code, false)) {
      ++depth_;
    } else if (code == "end") {
      --depth_;
    }
    if (depth_ == 0) done.push_back(std::exchange(program_, {}));
  }
  return done;
}

PrimaryServer::PrimaryServer(Options options, Snapshot snapshot, Program program)
    : options_(std::move(options)),
      snapshot_(std::move(snapshot)),
      program_(std::move(program)),
      loop_(options_.port, options_.address, [this](TcpConnection& client) { serve(client); }) {}

void PrimaryServer::serve(TcpConnection& client) {
  struct Outgoing {
    Clock::time_point due;
    Bytes package;
  };
  std::deque<Outgoing> out;  // FIFO: packages leave in the order they were made
  const auto queue = [&](Bytes package) {
    out.push_back(
        {Clock::now() + std::chrono::milliseconds(latency_ms_.load()), std::move(package)});
  };
  UrScriptSplitter splitter;
  queue(serializeVersion(options_.version));
  Clock::time_point next_state = Clock::now();
  while (!loop_.sessionOver()) {
    while (!out.empty() && out.front().due <= Clock::now()) {
      if (!client.sendAll(out.front().package, 1000ms).ok()) return;
      out.pop_front();
    }
    // Wait for the client's text at most until the next package is due.
    Clock::time_point wake = std::min(next_state, Clock::now() + 20ms);
    if (!out.empty()) wake = std::min(wake, out.front().due);
    const auto wait =
        std::max(0ms, std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now()));
    std::vector<std::uint8_t> got;
    const NetResult r = client.receiveSome(got, 4096, wait);
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) return;
    if (!got.empty()) {
      for (std::string& p :
           splitter.feed(std::string_view(reinterpret_cast<const char*>(got.data()), got.size()))) {
        ++programs_;
        if (program_) program_(std::move(p));
      }
    }
    if (Clock::now() >= next_state) {
      const PrimarySnapshot s = snapshot_ ? snapshot_() : PrimarySnapshot{};
      queue(serializeRobotState(&s.mode, &s.joints, &s.kinematics));
      for (const KeyMessage& m : s.messages) queue(serializeKey(m));
      ++states_;
      next_state += options_.period;
      if (next_state < Clock::now() - 1s) next_state = Clock::now();  // fell far behind: no burst
    }
  }
}

}  // namespace busboy
