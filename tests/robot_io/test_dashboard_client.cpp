// The dashboard client against the emulator's dashboard server on loopback (a free port): the
// welcome, every query, an action's outcomes (Done, Failed, FileNotFound, TooSoonAfterStop), the
// emulator's extra commands, the unknown-command reply, quit, a reply slower than the client's
// timeout (and the late reply not taken for the next call's), a server with a wrong welcome and
// a garbled reply refused with messages that say what came. Every wait is bounded.
#include "dashboard/dashboard_client.h"

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "emulator/dashboard_server.h"
#include "fake_peer.h"
#include "net/tcp.h"

namespace busboy {
namespace {

using test::FakePeer;
using test::holdOpen;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

// The emulator's side: a view the test sets, the outcome the next action gets, what was asked.
struct DashboardRig {
  DashboardRig() : server({0, "127.0.0.1", std::string(kDashboardWelcome)}, callbacks()) {}
  DashboardCallbacks callbacks() {
    DashboardCallbacks c;
    c.view = [this] {
      std::lock_guard lock(mutex);
      return view;
    };
    c.act = [this](const DashboardRequest& r) {
      std::lock_guard lock(mutex);
      acted.push_back(r);
      return outcome;
    };
    c.extra = [this](std::string_view line) -> std::optional<std::string> {
      if (line != "busboy protective_stop") return std::nullopt;
      std::lock_guard lock(mutex);
      view.safety_mode = UrSafetyMode::ProtectiveStop;
      return "busboy: protective stop";
    };
    return c;
  }
  void set(const std::function<void(DashboardView&)>& f) {
    std::lock_guard lock(mutex);
    f(view);
  }
  std::mutex mutex;
  DashboardView view;
  DashboardOutcome outcome = DashboardOutcome::Done;
  std::vector<DashboardRequest> acted;
  DashboardServer server;
};

TEST(DashboardClient, ConnectsAndAnswersEveryQuery) {
  DashboardRig cell;
  cell.set([](DashboardView& v) {
    v.robot_mode = UrRobotMode::Running;
    v.safety_mode = UrSafetyMode::Reduced;
    v.program_state = UrProgramState::Playing;
    v.loaded_program = "/programs/busboy.urp";
    v.remote_control = false;
  });
  DashboardClient client;
  const NetResult c = client.connect("127.0.0.1", cell.server.port());
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_TRUE(client.connected());

  const auto mode = client.robotMode();
  ASSERT_TRUE(mode.ok()) << mode.net.message;
  EXPECT_EQ(*mode.value, UrRobotMode::Running);
  EXPECT_EQ(mode.reply, "Robotmode: RUNNING");
  EXPECT_EQ(client.safetyMode().value, UrSafetyMode::Reduced);
  EXPECT_EQ(client.safetyStatus().value, UrSafetyMode::Reduced);
  const auto state = client.programState();
  ASSERT_TRUE(state.ok()) << state.net.message;
  EXPECT_EQ(state.value->state, UrProgramState::Playing);
  EXPECT_EQ(state.value->program, "busboy.urp");
  EXPECT_EQ(client.running().value, true);
  EXPECT_EQ(client.isInRemoteControl().value, false);
  const auto version = client.polyscopeVersion();
  ASSERT_TRUE(version.ok()) << version.net.message;
  EXPECT_EQ(version.value->major, 5);
  EXPECT_EQ(version.value->minor, 19);
  EXPECT_TRUE(version.value->eSeries());
  const auto loaded = client.loadedProgram();
  ASSERT_TRUE(loaded.ok()) << loaded.net.message;
  EXPECT_EQ(*loaded.value, std::optional<std::string>("/programs/busboy.urp"));
  // The server counts a reply once it is sent, which may be just after the client read it.
  for (int i = 0; i < 100 && cell.server.requestsAnswered() < 8; ++i)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(cell.server.requestsAnswered(), 8u);
  std::lock_guard lock(cell.mutex);
  EXPECT_TRUE(cell.acted.empty()) << "queries are answered from the view, never acted on";
}

TEST(DashboardClient, ActionsReportTheirOutcome) {
  DashboardRig cell;
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  EXPECT_TRUE(client.powerOn().done());
  EXPECT_TRUE(client.brakeRelease().done());
  const auto played = client.play();
  EXPECT_TRUE(played.done());
  EXPECT_EQ(played.reply, "Starting program");

  {
    std::lock_guard lock(cell.mutex);
    cell.outcome = DashboardOutcome::Failed;
  }
  const auto failed = client.play();
  ASSERT_TRUE(failed.ok()) << "a refusal is an answer, not a fault: " << failed.net.message;
  EXPECT_FALSE(failed.done());
  EXPECT_EQ(failed.value->outcome, DashboardOutcome::Failed);
  EXPECT_EQ(failed.reply, "Failed to execute: play");

  {
    std::lock_guard lock(cell.mutex);
    cell.outcome = DashboardOutcome::TooSoonAfterStop;
  }
  const auto unlock = client.unlockProtectiveStop();
  ASSERT_TRUE(unlock.ok()) << unlock.net.message;
  EXPECT_EQ(unlock.value->outcome, DashboardOutcome::TooSoonAfterStop);
  EXPECT_THAT(unlock.reply, HasSubstr("5s after occurrence"));

  {
    std::lock_guard lock(cell.mutex);
    cell.outcome = DashboardOutcome::FileNotFound;
  }
  const auto load = client.load("/programs/missing.urp");
  ASSERT_TRUE(load.ok()) << load.net.message;
  EXPECT_EQ(load.value->outcome, DashboardOutcome::FileNotFound);

  {
    std::lock_guard lock(cell.mutex);
    cell.outcome = DashboardOutcome::Done;
  }
  EXPECT_TRUE(client.closeSafetyPopup().done());
  EXPECT_TRUE(client.closePopup().done());
  EXPECT_TRUE(client.pause().done());
  EXPECT_TRUE(client.stop().done());
  EXPECT_TRUE(client.powerOff().done());

  std::lock_guard lock(cell.mutex);
  ASSERT_EQ(cell.acted.size(), 11u);
  EXPECT_EQ(cell.acted[0].command, DashboardCommand::PowerOn);
  EXPECT_EQ(cell.acted[5].command, DashboardCommand::Load);
  EXPECT_EQ(cell.acted[5].argument, "/programs/missing.urp");
  EXPECT_EQ(cell.acted[4].command, DashboardCommand::UnlockProtectiveStop);
}

TEST(DashboardClient, LoadWithoutAProgramIsRefusedBeforeSending) {
  DashboardRig cell;
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  EXPECT_THROW(client.load(""), std::invalid_argument);
  EXPECT_THROW(client.send("play\nstop"), std::invalid_argument);
  EXPECT_TRUE(client.robotMode().ok()) << "nothing half-sent disturbs the next call";
}

TEST(DashboardServer, ExtraCommandsGoToTheOwnerAndUnknownOnesAreSaidSo) {
  DashboardRig cell;
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  const auto injected = client.send("busboy protective_stop");
  ASSERT_TRUE(injected.ok()) << injected.net.message;
  EXPECT_EQ(*injected.value, "busboy: protective stop");
  EXPECT_EQ(client.safetyMode().value, UrSafetyMode::ProtectiveStop);

  const auto unknown = client.send("frobnicate the gripper");
  ASSERT_TRUE(unknown.ok()) << unknown.net.message;
  EXPECT_EQ(*unknown.value, "could not understand: 'frobnicate the gripper'");
  EXPECT_EQ(client.robotMode().value, UrRobotMode::PowerOff) << "the session goes on";
}

TEST(DashboardServer, QuitClosesAndTheNextClientIsServed) {
  DashboardRig cell;
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  const auto bye = client.quit();
  EXPECT_TRUE(bye.done()) << bye.net.message;
  EXPECT_EQ(bye.reply, "Disconnected");
  EXPECT_FALSE(client.connected());
  const auto after = client.robotMode();
  EXPECT_EQ(after.net.status, NetStatus::Closed);
  EXPECT_THAT(after.net.message, HasSubstr("not connected"));

  const NetResult again = client.connect("127.0.0.1", cell.server.port());
  ASSERT_TRUE(again.ok()) << again.message;
  EXPECT_TRUE(client.robotMode().ok());
  EXPECT_EQ(cell.server.clientsServed(), 2u);
  std::lock_guard lock(cell.mutex);
  EXPECT_TRUE(cell.acted.empty()) << "quit is the server's own business";
}

TEST(DashboardClient, AReplySlowerThanTheTimeoutIsATimeoutAndIsNotTakenForTheNext) {
  DashboardRig cell;
  cell.set([](DashboardView& v) { v.robot_mode = UrRobotMode::Idle; });
  DashboardClient client(100ms);
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  cell.server.addedLatency(400ms);
  const auto slow = client.running();
  EXPECT_EQ(slow.net.status, NetStatus::Timeout);
  EXPECT_THAT(slow.net.message, HasSubstr("no reply to dashboard 'running' within 100 ms"));
  EXPECT_FALSE(slow.value.has_value());

  cell.server.addedLatency(0ms);
  client.setReplyTimeout(3000ms);
  // The late "Program running: false" comes first and is dropped; this call reads its own.
  const auto mode = client.robotMode();
  ASSERT_TRUE(mode.ok()) << mode.net.message;
  EXPECT_EQ(*mode.value, UrRobotMode::Idle);
  EXPECT_EQ(client.running().value, false);
}

TEST(DashboardClient, AServerWithAnotherWelcomeIsRefused) {
  DashboardServer impostor({0, "127.0.0.1", "220 smtp.example.org ESMTP"}, {});
  DashboardClient client;
  const NetResult r = client.connect("127.0.0.1", impostor.port(), 2000ms);
  EXPECT_EQ(r.status, NetStatus::Error);
  EXPECT_THAT(r.message, HasSubstr("not a dashboard server"));
  EXPECT_THAT(r.message, HasSubstr("220 smtp.example.org ESMTP"));
  EXPECT_FALSE(client.connected());
}

TEST(DashboardClient, AServerThatSaysNothingIsATimeoutOnConnect) {
  FakePeer silent([](TcpConnection&, const std::atomic<bool>& stop) { holdOpen(stop); });
  DashboardClient client;
  const NetResult r = client.connect("127.0.0.1", silent.port(), 200ms);
  EXPECT_EQ(r.status, NetStatus::Timeout);
  EXPECT_THAT(r.message, HasSubstr("welcome"));
}

TEST(DashboardClient, AGarbledReplyIsAnErrorResultNamingIt) {
  FakePeer peer([](TcpConnection& c, const std::atomic<bool>& stop) {
    if (!c.sendText(std::string(kDashboardWelcome) + "\n", 1s).ok()) return;
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 100 && !stop && got.empty(); ++i) (void)c.receiveSome(got, 256, 50ms);
    (void)c.sendText("Robotmode: FLYING\n", 1s);
    holdOpen(stop);
  });
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port()).ok());
  const auto mode = client.robotMode();
  EXPECT_EQ(mode.net.status, NetStatus::Error);
  EXPECT_THAT(mode.net.message, HasSubstr("robotmode"));
  EXPECT_THAT(mode.net.message, HasSubstr("Robotmode: FLYING"));
  EXPECT_EQ(mode.reply, "Robotmode: FLYING");
  EXPECT_FALSE(mode.value.has_value());
}

TEST(DashboardClient, ADroppedConnectionIsClosedAndNothingIsRetried) {
  DashboardRig cell;
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  ASSERT_TRUE(client.robotMode().ok());
  cell.server.dropClient();
  DashboardResult<UrRobotMode> r;
  for (int i = 0; i < 50; ++i) {  // the drop takes effect within the server's 20 ms poll
    r = client.robotMode();
    if (!r.ok()) break;
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(r.net.status, NetStatus::Closed) << r.net.message;
  EXPECT_FALSE(client.connected()) << "the client never reconnects by itself";
}

TEST(DashboardClient, NobodyListeningIsRefused) {
  std::uint16_t port = 0;
  {
    TcpListener probe(0);  // a port that was free a moment ago and is closed now
    port = probe.port();
  }
  DashboardClient client;
  const NetResult r = client.connect("127.0.0.1", port, 500ms);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(client.robotMode().net.status, NetStatus::Closed);
}

TEST(DashboardClient, CallsFromSeveralThreadsEachGetTheirOwnReply) {
  DashboardRig cell;
  cell.set([](DashboardView& v) { v.robot_mode = UrRobotMode::Running; });
  DashboardClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", cell.server.port()).ok());
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) {
        if (t % 2 == 0) {
          if (client.robotMode().value != UrRobotMode::Running) ++wrong;
        } else if (client.running().value != false) {
          ++wrong;
        }
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(DashboardServer, ServesSeveralClientsAtOnce) {
  // The console stays connected while an operator's terminal injects a fault.
  DashboardRig cell;
  DashboardClient console, terminal;
  ASSERT_TRUE(console.connect("127.0.0.1", cell.server.port(), 2s).ok());
  ASSERT_TRUE(terminal.connect("127.0.0.1", cell.server.port(), 2s).ok());
  const DashboardResult<std::string> injected = terminal.send("busboy protective_stop");
  ASSERT_TRUE(injected.ok()) << injected.net.message;
  const DashboardResult<UrSafetyMode> seen = console.safetyMode();
  ASSERT_TRUE(seen.ok()) << seen.net.message;
  EXPECT_EQ(*seen.value, UrSafetyMode::ProtectiveStop);
  EXPECT_EQ(cell.server.clientsServed(), 2u);
}

}  // namespace
}  // namespace busboy
