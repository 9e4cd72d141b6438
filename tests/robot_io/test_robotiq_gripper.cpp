// RobotiqGripper (robotiq_gripper.h) over RobotiqSocketLink against the emulator's URCap socket
// server on a free loopback port: activation, grasps with and without an item, Return against
// UntilStopped, stop() and the stop token, refused arguments, an injected fault and its reset,
// the calibration run, and timeouts when the server is slower than the link allows. Every wait
// is bounded; where a test needs the fingers mid-travel it runs the emulator at time scale 1 and
// the slowest speed (a 4 s close) and stops the move itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <thread>

#include "emulator/emulated_gripper.h"
#include "emulator/gripper_socket_server.h"
#include "net/tcp.h"
#include "robotiq/robotiq_gripper.h"
#include "robotiq/robotiq_socket_link.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

constexpr double kSlowest = kRobotiq2F85MinSpeed;  // m/s
constexpr double kFastest = kRobotiq2F85MaxSpeed;  // m/s
constexpr double kForce = 100.0;                   // N

class RobotiqGripperSocket : public ::testing::Test {
 protected:
  // Builds the emulator, its server and the driver; `timeout` is the link's.
  void start(double time_scale, std::chrono::milliseconds timeout = 500ms) {
    emulated = std::make_unique<EmulatedGripper>(EmulatedGripper::Options{time_scale});
    server = std::make_unique<GripperSocketServer>(*emulated, GripperSocketServer::Options{0});
    RobotiqSocketLinkConnected c =
        RobotiqSocketLink::connect("127.0.0.1", server->port(), RobotiqSocketLinkOptions{timeout});
    ASSERT_TRUE(c.result) << c.result.message;
    gripper = std::make_unique<RobotiqGripper>(std::move(c.link));
  }
  void startActive(double time_scale) {
    start(time_scale);
    const DeviceResult r = gripper->activate();
    ASSERT_TRUE(r) << r.message;
  }
  // Waits (bounded, 5 s) until the fingers are seen moving.
  bool seenMoving() {
    for (int i = 0; i < 500; ++i) {
      if (gripper->state().object == GripperObjectStatus::Moving) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

  // Destroyed in reverse: the driver first, the emulator last.
  std::unique_ptr<EmulatedGripper> emulated;
  std::unique_ptr<GripperSocketServer> server;
  std::unique_ptr<RobotiqGripper> gripper;
};

TEST(RobotiqSocketLink, NotConnectedWhenNothingListens) {
  std::uint16_t port = 0;
  { port = TcpListener(0).port(); }  // a free port, closed again
  const RobotiqSocketLinkConnected c = RobotiqSocketLink::connect("127.0.0.1", port);
  EXPECT_EQ(c.result.status, DeviceStatus::NotConnected);
  EXPECT_THAT(c.result.message, HasSubstr("127.0.0.1:" + std::to_string(port)));
  EXPECT_EQ(c.link, nullptr);
}

// A fake URCap on a bare listener: the exact line the link sends, and what it does with the reply.
std::string exchangeWithFakeUrcap(const std::string& reply, DeviceResult& written) {
  TcpListener listener(0);
  RobotiqSocketLinkConnected c = RobotiqSocketLink::connect("127.0.0.1", listener.port());
  EXPECT_TRUE(c.result) << c.result.message;
  if (!c.link) return {};
  RobotiqActionRequest r;
  r.activate = true;
  r.go_to = true;
  r.position = 128;
  r.speed = 255;
  r.force = 150;
  std::thread writer([&] { written = c.link->write(r); });
  std::optional<TcpConnection> peer = listener.accept(1000ms);
  std::vector<std::uint8_t> got;
  for (int i = 0; peer && i < 50 && std::find(got.begin(), got.end(), '\n') == got.end(); ++i) {
    peer->receiveSome(got, 256, 20ms);
  }
  if (peer) peer->sendText(reply, 500ms);
  writer.join();
  return std::string(got.begin(), got.end());
}

TEST(RobotiqSocketLink, WritesOneSetLineAndAwaitsAck) {
  DeviceResult written;
  // GTO last, as ur_rtde's move sends it: the position is set when the motion starts.
  EXPECT_EQ(exchangeWithFakeUrcap("ack", written), "SET ACT 1 POS 128 SPE 255 FOR 150 GTO 1\n");
  EXPECT_TRUE(written) << written.message;
  exchangeWithFakeUrcap("nack", written);
  EXPECT_EQ(written.status, DeviceStatus::Fault);
  EXPECT_THAT(written.message, HasSubstr("expected 'ack', got 'nac'"));
}

TEST_F(RobotiqGripperSocket, ActivatesAndReportsActive) {
  start(1000.0);
  EXPECT_EQ(gripper->link().describe(), "socket 127.0.0.1:" + std::to_string(server->port()));
  GripperState s = gripper->state();
  EXPECT_EQ(s.status, DeviceStatus::NotReady);
  EXPECT_FALSE(s.active);
  const DeviceResult r = gripper->activate();
  ASSERT_TRUE(r) << r.message;
  s = gripper->state();
  EXPECT_EQ(s.status, DeviceStatus::Ok);
  EXPECT_TRUE(s.active);
  EXPECT_NEAR(s.width, kRobotiq2F85Stroke, 1e-9);  // count 3: fully open
  EXPECT_NE(s.stamp, DeviceClock::time_point{});
  EXPECT_GT(server->linesAnswered(), 0u);
}

TEST_F(RobotiqGripperSocket, MoveBeforeActivationIsNotReady) {
  start(1000.0);
  const DeviceResult r = gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {});
  EXPECT_EQ(r.status, DeviceStatus::NotReady);
  EXPECT_THAT(r.message, HasSubstr("not activated"));
}

TEST_F(RobotiqGripperSocket, GraspOnAnItemHoldsIt) {
  startActive(1000.0);
  const DeviceResult r = gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {});
  ASSERT_TRUE(r) << r.message;
  const GripperState s = gripper->state();
  EXPECT_TRUE(s.holding());
  // The request went 4 mm beyond the item (the squeeze); the fingers stopped on it there.
  const RobotiqCalibration nominal = RobotiqCalibration::nominal();
  EXPECT_EQ(emulated->lastRequest().position, nominal.countFor(0.026));
  EXPECT_NEAR(s.width, 0.026, nominal.metresPerCount());
  EXPECT_EQ(s.status, DeviceStatus::Ok);
}

TEST_F(RobotiqGripperSocket, EmptyGraspAndFullCloseHoldNothing) {
  startActive(1000.0);
  emulated->emptyNextGrasps(1);
  DeviceResult r = gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {});
  ASSERT_TRUE(r) << r.message;  // the move worked; that nothing is held is the state's to tell
  EXPECT_FALSE(gripper->state().holding());
  EXPECT_EQ(gripper->state().object, GripperObjectStatus::AtPosition);
  r = gripper->moveTo(kRobotiq2F85Stroke, kFastest, kForce, FingerWait::UntilStopped, {});
  ASSERT_TRUE(r) << r.message;
  EXPECT_NEAR(gripper->state().width, kRobotiq2F85Stroke, 1e-9);
  r = gripper->moveTo(0.0, kFastest, kForce, FingerWait::UntilStopped, {});
  ASSERT_TRUE(r) << r.message;
  EXPECT_FALSE(gripper->state().holding());
  EXPECT_NEAR(gripper->state().width, 0.0, 1e-9);
}

TEST_F(RobotiqGripperSocket, ReturnComesBackWhileTheFingersMove) {
  startActive(1.0);
  const DeviceResult r = gripper->moveTo(0.0, kSlowest, kForce, FingerWait::Return, {});
  ASSERT_TRUE(r) << r.message;
  EXPECT_EQ(emulated->lastRequest().position, RobotiqCalibration::nominal().closedCount());
  EXPECT_TRUE(emulated->lastRequest().go_to);
  EXPECT_TRUE(seenMoving());
  EXPECT_TRUE(gripper->stop());
  EXPECT_FALSE(emulated->lastRequest().go_to);
}

TEST_F(RobotiqGripperSocket, StopFromAnotherThreadCancelsTheMove) {
  startActive(1.0);
  DeviceResult moved;
  std::thread mover(
      [&] { moved = gripper->moveTo(0.0, kSlowest, kForce, FingerWait::UntilStopped, {}); });
  const bool moving = seenMoving();
  const DeviceResult stopped = gripper->stop();
  mover.join();
  ASSERT_TRUE(moving);
  EXPECT_TRUE(stopped) << stopped.message;
  EXPECT_EQ(moved.status, DeviceStatus::Cancelled);
  EXPECT_THAT(moved.message, HasSubstr("stopped on request"));
  // The fingers hold where they stopped.
  EXPECT_FALSE(emulated->lastRequest().go_to);
  const int held = emulated->status().position;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(emulated->status().position, held);
  EXPECT_LT(held, RobotiqCalibration::nominal().closedCount());
}

TEST_F(RobotiqGripperSocket, StopTokenCancelsTheMove) {
  startActive(1.0);
  std::stop_source source;
  DeviceResult moved;
  std::thread mover([&] {
    moved = gripper->moveTo(0.0, kSlowest, kForce, FingerWait::UntilStopped, source.get_token());
  });
  const bool moving = seenMoving();
  source.request_stop();
  mover.join();
  ASSERT_TRUE(moving);
  EXPECT_EQ(moved.status, DeviceStatus::Cancelled);
  EXPECT_FALSE(emulated->lastRequest().go_to);
}

TEST_F(RobotiqGripperSocket, OutOfRangeArgumentsAreRefusedNamingTheValue) {
  startActive(1000.0);
  const auto refused = [&](double width, double speed, double force) {
    const DeviceResult r = gripper->moveTo(width, speed, force, FingerWait::UntilStopped, {});
    EXPECT_EQ(r.status, DeviceStatus::InvalidCommand);
    return r.message;
  };
  EXPECT_THAT(refused(0.2, kFastest, kForce), HasSubstr("opening 0.2 m"));
  EXPECT_THAT(refused(0.03, 1.0, kForce), HasSubstr("speed 1 m/s"));
  EXPECT_THAT(refused(0.03, kFastest, 500.0), HasSubstr("force 500 N"));
  EXPECT_THAT(refused(-0.01, kFastest, kForce), HasSubstr("Robotiq gripper (socket 127.0.0.1:"));
  EXPECT_NEAR(gripper->state().width, kRobotiq2F85Stroke, 1e-9);  // nothing moved
}

TEST_F(RobotiqGripperSocket, InjectedFaultIsReportedAndResetClearsIt) {
  startActive(1000.0);
  emulated->injectFault(static_cast<std::uint8_t>(RobotiqFault::OverCurrent));
  GripperState s = gripper->state();
  EXPECT_EQ(s.status, DeviceStatus::Fault);
  EXPECT_THAT(s.fault, HasSubstr("over-current"));
  const DeviceResult refused =
      gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {});
  EXPECT_EQ(refused.status, DeviceStatus::Fault);
  EXPECT_THAT(refused.message, HasSubstr("0x0E"));
  const DeviceResult reset = gripper->resetFault();
  ASSERT_TRUE(reset) << reset.message;
  s = gripper->state();
  EXPECT_EQ(s.status, DeviceStatus::Ok);
  EXPECT_TRUE(s.fault.empty());
  EXPECT_TRUE(gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {}));
  EXPECT_TRUE(gripper->state().holding());
}

TEST_F(RobotiqGripperSocket, CalibrationMeasuresBothEnds) {
  startActive(1000.0);
  const RobotiqCalibrationResult c = gripper->calibrate();
  ASSERT_TRUE(c.result) << c.result.message;
  ASSERT_TRUE(c.calibration.has_value());
  EXPECT_EQ(c.calibration->openCount(), 3);
  EXPECT_EQ(c.calibration->closedCount(), 230);
  EXPECT_EQ(gripper->calibration().closedCount(), 230);
}

TEST_F(RobotiqGripperSocket, SlowServerGivesTimeoutAndTheLinkRecovers) {
  start(1000.0, 100ms);
  ASSERT_TRUE(gripper->activate());
  server->addedLatency(300ms);
  const GripperState late = gripper->state();
  EXPECT_EQ(late.status, DeviceStatus::Timeout);
  EXPECT_TRUE(late.active);  // the newest values known stay
  const DeviceResult moved = gripper->moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {});
  EXPECT_EQ(moved.status, DeviceStatus::Timeout);
  EXPECT_THAT(moved.message, HasSubstr("within 100 ms"));
  server->addedLatency(0ms);
  // The link reconnects; the server finishes the old client's late replies first (bounded).
  DeviceStatus status = DeviceStatus::Timeout;
  for (int i = 0; i < 50 && status != DeviceStatus::Ok; ++i) status = gripper->state().status;
  EXPECT_EQ(status, DeviceStatus::Ok);
  EXPECT_GE(server->clientsServed(), 2u);
}

// A gripper that takes every request but never leaves "activation under way" (a 2F-85 whose
// fingers are blocked, or powered too weakly to finish the stroke).
class NeverActivatingLink final : public RobotiqLink {
 public:
  DeviceResult write(const RobotiqActionRequest& request) override {
    activated_ = request.activate;
    return DeviceResult::ok();
  }
  DeviceResult read(RobotiqStatus& status) override {
    status = RobotiqStatus{};
    status.activated = activated_;
    status.activation = activated_ ? RobotiqActivation::Activating : RobotiqActivation::Reset;
    return DeviceResult::ok();
  }
  std::string describe() const override { return "socket 127.0.0.1:63352"; }

 private:
  bool activated_ = false;
};

TEST(RobotiqGripper, AGripperThatNeverActivatesTimesOutNamingItselfAndStaysNotReady) {
  RobotiqGripperOptions options;
  options.activation_timeout = 200ms;
  RobotiqGripper gripper(std::make_unique<NeverActivatingLink>(), options);
  const DeviceResult r = gripper.activate();
  EXPECT_EQ(r.status, DeviceStatus::Timeout);
  EXPECT_THAT(r.message, HasSubstr("socket 127.0.0.1:63352"));
  EXPECT_THAT(r.message, HasSubstr("activation"));
  EXPECT_THAT(r.message, HasSubstr("200 ms"));
  // Nothing changed: the gripper is not active and refuses to move.
  EXPECT_FALSE(gripper.state().active);
  EXPECT_EQ(gripper.moveTo(0.03, kFastest, kForce, FingerWait::UntilStopped, {}).status,
            DeviceStatus::NotReady);
}

TEST(RobotiqSocketServer, BadLinesGetNoAnswerAndAreCounted) {
  EmulatedGripper emulated(EmulatedGripper::Options{1000.0});
  GripperSocketServer server(emulated, GripperSocketServer::Options{0});
  Connected c = TcpConnection::connect("127.0.0.1", server.port(), 500ms);
  ASSERT_TRUE(c.result.ok()) << c.result.message;
  ASSERT_TRUE(c.connection.sendText("HELLO\nGET XYZ\nSET STA 3\nGET STA\n", 500ms).ok());
  // Only the last line is a request: its reply is all that comes back.
  std::vector<std::uint8_t> got;
  for (int i = 0; i < 50 && got.size() < 6; ++i) c.connection.receiveSome(got, 64, 100ms);
  EXPECT_EQ(std::string(got.begin(), got.end()), "STA 0\n");
  EXPECT_EQ(server.badLines(), 3u);
  EXPECT_EQ(server.linesAnswered(), 1u);
}

}  // namespace
}  // namespace busboy
