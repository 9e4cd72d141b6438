// The primary interface's client against the emulator's primary server on loopback (a free
// port): the version message on connect, the state's values round-tripped, key messages
// delivered once each, a def program and a one-liner delivered as programs also when TCP splits
// them, a dropped connection, a silent controller (the watchdog) and an out-of-step stream seen
// as lost, and a package that does not parse counted while the stream goes on. The script
// splitter's rules on their own. Every wait is bounded.
#include "primary/primary_client.h"

#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "emulator/primary_server.h"
#include "fake_peer.h"
#include "net/tcp.h"
#include "waits.h"

namespace busboy {
namespace {

using test::eventually;
using test::FakePeer;
using test::holdOpen;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

RobotModeData someMode() {
  RobotModeData m;
  m.timestamp = 123456789;
  m.real_robot_connected = true;
  m.real_robot_enabled = true;
  m.robot_power_on = true;
  m.protective_stopped = true;
  m.robot_mode = 7;
  m.target_speed_fraction = 0.5;
  m.speed_scaling = 0.25;
  m.target_speed_fraction_limit = 1.0;
  return m;
}

JointData someJoints() {
  JointData j{};
  for (std::size_t i = 0; i < j.size(); ++i) {
    const double x = static_cast<double>(i);
    j[i] = {0.1 * x - 1.0, 0.1 * x - 0.9, 0.01 * x, 1.5f, 48.0f, 30.5f, 35.25f, 253};
  }
  return j;
}

KinematicsInfo someKinematics() {
  KinematicsInfo k;
  k.checksum = {1, 2, 3, 4, 5, 6};
  k.dh_a = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  k.dh_d = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  k.dh_alpha = {1.570796327, 0.0, 0.0, 1.570796327, -1.570796327, 0.0};
  k.calibration_status = 2;
  return k;
}

KeyMessage key(const std::string& title, const std::string& text) {
  KeyMessage m;
  m.source = -2;
  m.title = title;
  m.text = text;
  return m;
}

// The emulator's side: the state it reports, key messages waiting to go, programs received.
struct PrimaryController {
  explicit PrimaryController(PrimaryServer::Options options = {0})
      : server(
            std::move(options),
            [this] {
              std::lock_guard lock(mutex);
              PrimarySnapshot s{someMode(), someJoints(), someKinematics(),
                                std::exchange(outbox, {})};
              return s;
            },
            [this](std::string p) {
              std::lock_guard lock(mutex);
              programs.push_back(std::move(p));
            }) {}
  void post(KeyMessage m) {
    std::lock_guard lock(mutex);
    outbox.push_back(std::move(m));
  }
  std::vector<std::string> received() {
    std::lock_guard lock(mutex);
    return programs;
  }
  std::mutex mutex;
  std::vector<KeyMessage> outbox;
  std::vector<std::string> programs;
  PrimaryServer server;
};

TEST(PrimaryClient, ReceivesTheVersionAndTheStateValues) {
  PrimaryServer::Options o{0};
  o.version = {0, -2, "URControl", 5, 24, 0, 0, "04-10-2025, 00:25:33"};
  PrimaryController robot(o);
  PrimaryClient client;
  const NetResult r = client.connect("127.0.0.1", robot.server.port());
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(eventually([&] {
    return client.version() && client.robotMode() && client.joints() && client.kinematics();
  }));
  EXPECT_EQ(*client.version(), o.version);
  EXPECT_EQ(client.robotMode()->value, someMode());
  EXPECT_EQ(client.joints()->value, someJoints());
  EXPECT_EQ(client.kinematics()->value, someKinematics());
  EXPECT_LE(client.robotMode()->at, std::chrono::steady_clock::now());
  EXPECT_FALSE(client.lost());
  EXPECT_EQ(client.parseErrors(), 0u);
}

TEST(PrimaryClient, KeyMessagesAreDeliveredOnceInOrder) {
  PrimaryController robot;
  PrimaryClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", robot.server.port()).ok());
  robot.post(key("PROGRAM_XXX_STARTED", "busboy_move_7"));
  robot.post(key("PROGRAM_XXX_STOPPED", "busboy_move_7"));
  std::vector<KeyMessage> got;
  ASSERT_TRUE(eventually([&] {
    for (KeyMessage& m : client.takeKeyMessages()) got.push_back(std::move(m));
    return got.size() >= 2;
  }));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].title, "PROGRAM_XXX_STARTED");
  EXPECT_EQ(got[1].title, "PROGRAM_XXX_STOPPED");
  EXPECT_EQ(got[1].text, "busboy_move_7");
  // Three more periods: nothing is sent twice.
  const std::uint64_t states = robot.server.statesSent();
  ASSERT_TRUE(eventually(
      [&] { return robot.server.statesSent() >= states + 3 && client.packagesReceived() >= 4; }));
  std::this_thread::sleep_for(50ms);
  EXPECT_TRUE(client.takeKeyMessages().empty());
}

TEST(PrimaryClient, ADefProgramAndAOneLinerArriveAsPrograms) {
  PrimaryController robot;
  PrimaryClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", robot.server.port()).ok());
  const std::string program =
      "def busboy_move_3():\n"
      "  write_output_integer_register(24, 3)\n"
      "  if get_digital_in(0):\n"
      "    movej([0, -1.57, 1.57, -1.57, -1.57, 0], a=1.4, v=1.05)\n"
      "  else:\n"
      "    stopj(2)\n"
      "  end\n"
      "  write_output_integer_register(25, 3)\n"
      "end\n";
  ASSERT_TRUE(client.sendScript(program).ok());
  ASSERT_TRUE(client.sendScript("stopj(2)").ok()) << "the missing '\\n' is added";
  ASSERT_TRUE(eventually([&] { return robot.received().size() >= 2; }));
  EXPECT_THAT(robot.received(), ElementsAre(program, "stopj(2)\n"));
  EXPECT_EQ(robot.server.programsReceived(), 2u);
}

TEST(PrimaryServer, AProgramSplitAcrossSeveralWritesArrivesWhole) {
  PrimaryController robot;
  auto [c, r] = TcpConnection::connect("127.0.0.1", robot.server.port(), 1000ms);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<std::string> pieces = {"def busboy_st", "op():\n  sto", "pj(2)\nen",
                                           "d\nsocket_cl",  "ose()",        "\n"};
  for (const std::string& p : pieces) {
    ASSERT_TRUE(c.sendText(p, 1000ms).ok());
    std::this_thread::sleep_for(30ms);  // separate TCP segments, each read on its own
  }
  ASSERT_TRUE(eventually([&] { return robot.received().size() >= 2; }));
  EXPECT_THAT(robot.received(),
              ElementsAre("def busboy_stop():\n  stopj(2)\nend\n", "socket_close()\n"));
}

TEST(PrimaryScriptSplitter, CountsNestedBlocksAndSkipsBlankLines) {
  UrScriptSplitter s;
  const std::string text =
      "\n# a comment\n"
      "def f():\n"
      "  thread t():  # a worker\n"
      "    while True:\n"
      "      sync()\n"
      "    end\n"
      "  end\n"
      "  for i in range(3):\n"
      "    sleep(0.1)\n"
      "  end\n"
      "end\n"
      "textmsg(\"hi\")\r\n";
  std::vector<std::string> all;
  for (const char ch : text) {  // one byte at a time: the worst split TCP can make
    for (std::string& p : s.feed(std::string_view(&ch, 1))) all.push_back(std::move(p));
  }
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0], text.substr(text.find("def"), text.find("textmsg") - text.find("def")));
  EXPECT_EQ(all[1], "textmsg(\"hi\")\r\n");
  EXPECT_EQ(s.pending(), 0u);
  EXPECT_TRUE(s.feed("def g():\n  stopj(2)\n").empty()) << "no program before its end";
  EXPECT_GT(s.pending(), 0u);
  EXPECT_THAT(s.feed("end\n"), ElementsAre("def g():\n  stopj(2)\nend\n"));
}

TEST(PrimaryClient, ADroppedClientIsLostWithAReason) {
  PrimaryController robot;
  PrimaryClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", robot.server.port()).ok());
  ASSERT_TRUE(eventually([&] { return client.robotMode().has_value(); }));
  robot.server.dropClient();
  ASSERT_TRUE(eventually([&] { return client.lost(); }));
  EXPECT_THAT(client.lostReason(), HasSubstr("closed"));
  const NetResult sent = client.sendScript("stopj(2)");
  EXPECT_EQ(sent.status, NetStatus::Closed);
  client.disconnect();
  // Never reconnected by itself; connecting again is the caller's choice, and it works.
  ASSERT_TRUE(client.connect("127.0.0.1", robot.server.port()).ok());
  EXPECT_FALSE(client.lost());
  EXPECT_TRUE(eventually([&] { return client.robotMode().has_value(); }));
  EXPECT_EQ(robot.server.clientsServed(), 2u);
}

TEST(PrimaryClient, ASilentControllerIsLostByTheWatchdog) {
  FakePeer silent([](TcpConnection&, const std::atomic<bool>& stop) { holdOpen(stop); });
  PrimaryClient client(200ms);
  ASSERT_TRUE(client.connect("127.0.0.1", silent.port()).ok());
  ASSERT_TRUE(eventually([&] { return client.lost(); }));
  EXPECT_THAT(client.lostReason(), HasSubstr("no primary interface package for 200 ms"));
}

TEST(PrimaryClient, APackageThatDoesNotParseIsCountedAndTheStreamGoesOn) {
  FakePeer peer([](TcpConnection& c, const std::atomic<bool>& stop) {
    // ROBOT_STATE whose one sub-package claims 100 bytes in a 10-byte package.
    const Bytes corrupt = {0, 0, 0, 10, kPrimaryRobotState, 0, 0, 0, 100, 0};
    const RobotModeData mode = someMode();
    (void)c.sendAll(corrupt, 1s);
    (void)c.sendAll(serializeRobotState(&mode, nullptr, nullptr), 1s);
    holdOpen(stop);
  });
  PrimaryClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port()).ok());
  ASSERT_TRUE(eventually([&] { return client.robotMode().has_value(); }));
  EXPECT_EQ(client.parseErrors(), 1u);
  EXPECT_THAT(client.lastParseError(), HasSubstr("127.0.0.1"));
  EXPECT_EQ(client.packagesReceived(), 2u);
  EXPECT_FALSE(client.lost());
}

TEST(PrimaryClient, AStreamOutOfStepIsLost) {
  FakePeer peer([](TcpConnection& c, const std::atomic<bool>& stop) {
    (void)c.sendAll(Bytes{0, 0, 0, 2, kPrimaryRobotState}, 1s);  // a size below the header's 5
    holdOpen(stop);
  });
  PrimaryClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port()).ok());
  ASSERT_TRUE(eventually([&] { return client.lost(); }));
  EXPECT_THAT(client.lostReason(), HasSubstr("out of step"));
}

TEST(PrimaryClient, SendingWithoutAConnectionSaysSo) {
  PrimaryClient client;
  const NetResult r = client.sendScript("stopj(2)");
  EXPECT_EQ(r.status, NetStatus::Closed);
  EXPECT_THAT(r.message, HasSubstr("not connected"));
}

}  // namespace
}  // namespace busboy
