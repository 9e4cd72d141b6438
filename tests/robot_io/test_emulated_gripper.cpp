// The emulator's 2F-85 (emulated_gripper.h): activation in two steps, the fingers travelling at
// the speed rSP means, the emulator's world rule for items, faults and their reset, empty grasps.
// A large time scale makes a 4 s move take milliseconds; where a test looks at the fingers
// mid-travel it uses time scale 1 and bounds what it reads by the wall time around the read, so
// no assertion depends on how fast the machine is.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "emulator/emulated_gripper.h"
#include "robotiq/robotiq_calibration.h"

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
constexpr double kFast = 1000.0;  // simulated s per wall s

RobotiqActionRequest activation() {
  RobotiqActionRequest r;
  r.activate = true;
  return r;
}

RobotiqActionRequest goTo(int position, int speed = 255, int force = 100) {
  RobotiqActionRequest r = activation();
  r.go_to = true;
  r.position = static_cast<std::uint8_t>(position);
  r.speed = static_cast<std::uint8_t>(speed);
  r.force = static_cast<std::uint8_t>(force);
  return r;
}

// Polls (bounded: 5 s wall) until `done` holds for the status; returns the last status read.
template <typename Done>
RobotiqStatus waitFor(const EmulatedGripper& g, Done done) {
  RobotiqStatus s = g.status();
  for (int i = 0; i < 5000 && !done(s); ++i) {
    std::this_thread::sleep_for(1ms);
    s = g.status();
  }
  return s;
}

RobotiqStatus settled(const EmulatedGripper& g) {
  return waitFor(g, [](const RobotiqStatus& s) { return s.object != GripperObjectStatus::Moving; });
}

void activate(EmulatedGripper& g) {
  g.request(RobotiqActionRequest{});
  g.request(activation());
  ASSERT_EQ(
      waitFor(g, [](const RobotiqStatus& s) { return s.activation == RobotiqActivation::Active; })
          .activation,
      RobotiqActivation::Active);
}

TEST(EmulatedGripper, StartsResetAndOpen) {
  const EmulatedGripper g;
  const RobotiqStatus s = g.status();
  EXPECT_EQ(s.activation, RobotiqActivation::Reset);
  EXPECT_FALSE(s.activated);
  EXPECT_EQ(s.position, EmulatedGripper::kOpenCount);
  EXPECT_EQ(s.fault, 0);
  EXPECT_THROW(EmulatedGripper(EmulatedGripper::Options{0.0}), std::invalid_argument);
}

TEST(EmulatedGripper, ActivationReportsActivatingThenActive) {
  // Time scale 0.01: the 0.5 s activation lasts 50 s of wall time, so STA 1 is certain.
  EmulatedGripper slow(EmulatedGripper::Options{0.01});
  slow.request(activation());
  RobotiqStatus s = slow.status();
  EXPECT_TRUE(s.activated);
  EXPECT_EQ(s.activation, RobotiqActivation::Activating);
  // A motion before the activation finished: fault 0x05, and the fingers stay.
  slow.request(goTo(200));
  s = slow.status();
  EXPECT_EQ(s.fault, static_cast<std::uint8_t>(RobotiqFault::ActionDelayed));
  EXPECT_EQ(s.position, EmulatedGripper::kOpenCount);

  EmulatedGripper fast(EmulatedGripper::Options{kFast});
  activate(fast);
  EXPECT_EQ(fast.status().fault, 0);
  fast.request(RobotiqActionRequest{});  // a reset
  EXPECT_EQ(fast.status().activation, RobotiqActivation::Reset);
  EXPECT_FALSE(fast.status().activated);
}

TEST(EmulatedGripper, MotionWithoutActivationBitIsFault07) {
  EmulatedGripper g(EmulatedGripper::Options{kFast});
  RobotiqActionRequest r = goTo(200);
  r.activate = false;
  g.request(r);
  const RobotiqStatus s = g.status();
  EXPECT_EQ(s.fault, static_cast<std::uint8_t>(RobotiqFault::ActivationBitNotSet));
  EXPECT_EQ(s.activation, RobotiqActivation::Reset);
  EXPECT_EQ(s.position, EmulatedGripper::kOpenCount);
  // A reset without rGTO clears it.
  g.request(RobotiqActionRequest{});
  EXPECT_EQ(g.status().fault, 0);
}

TEST(EmulatedGripper, FingersTravelAtTheSpeedRspMeans) {
  EmulatedGripper g;  // time scale 1
  activate(g);
  const double rate = kRobotiq2F85MinSpeed / RobotiqCalibration::nominal().metresPerCount();
  const auto t0 = Clock::now();
  g.request(goTo(200, 0));
  const auto t1 = Clock::now();
  std::this_thread::sleep_for(200ms);
  const auto t2 = Clock::now();
  const RobotiqStatus s = g.status();
  const auto t3 = Clock::now();
  const auto secs = [](auto d) { return std::chrono::duration<double>(d).count(); };
  // The read happened between t2 and t3, the request between t0 and t1.
  const double lo = EmulatedGripper::kOpenCount + rate * secs(t2 - t1) - 1;
  const double hi = std::min(200.0, EmulatedGripper::kOpenCount + rate * secs(t3 - t0) + 1);
  EXPECT_GE(s.position, lo);
  EXPECT_LE(s.position, hi);
  if (s.position < 200) {
    EXPECT_EQ(s.object, GripperObjectStatus::Moving);
    EXPECT_GT(s.current, 0);
  }
  EXPECT_EQ(s.requested_position, 200);
  EXPECT_TRUE(s.go_to);
  // rGTO 0 holds the fingers where they are.
  RobotiqActionRequest hold = goTo(200, 0);
  hold.go_to = false;
  g.request(hold);
  const int held = g.status().position;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(g.status().position, held);
}

TEST(EmulatedGripper, CloseShortOfFullMeetsAnItem) {
  EmulatedGripper g(EmulatedGripper::Options{kFast});
  activate(g);
  g.request(goTo(100));
  RobotiqStatus s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::StoppedClosing);
  EXPECT_EQ(s.position, 100);
  // Opening ends at the open end with nothing met, whatever below it was asked for.
  g.request(goTo(0));
  s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::AtPosition);
  EXPECT_EQ(s.position, EmulatedGripper::kOpenCount);
  // Just short of the limit an item is still met; from the limit on, nothing is.
  g.request(goTo(EmulatedGripper::kItemLimitCount - 1));
  s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::StoppedClosing);
  g.request(goTo(EmulatedGripper::kItemLimitCount));
  s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::AtPosition);
  EXPECT_EQ(s.position, EmulatedGripper::kItemLimitCount);
  g.request(goTo(255));
  s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::AtPosition);
  EXPECT_EQ(s.position, EmulatedGripper::kClosedCount);
  EXPECT_EQ(s.requested_position, 255);
}

TEST(EmulatedGripper, InjectedFaultStopsTheFingersUntilReset) {
  EmulatedGripper g;  // time scale 1: the slow close is still under way when the fault comes
  activate(g);
  g.request(goTo(200, 0));
  std::this_thread::sleep_for(20ms);
  g.injectFault(static_cast<std::uint8_t>(RobotiqFault::OverCurrent));
  const RobotiqStatus at_fault = g.status();
  EXPECT_EQ(at_fault.fault, 0x0E);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(g.status().position, at_fault.position);
  // Motion requests are ignored while the fault stands.
  g.request(goTo(10));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(g.status().position, at_fault.position);
  EXPECT_EQ(g.status().fault, 0x0E);
  // rACT 0 then 1 clears it.
  activate(g);
  EXPECT_EQ(g.status().fault, 0);
  EXPECT_THROW(g.injectFault(0), std::invalid_argument);
  EXPECT_THROW(g.injectFault(0x10), std::invalid_argument);
}

TEST(EmulatedGripper, EmptyGraspsMeetNothing) {
  EmulatedGripper g(EmulatedGripper::Options{kFast});
  activate(g);
  g.emptyNextGrasps(1);
  g.request(goTo(100));
  RobotiqStatus s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::AtPosition);
  EXPECT_EQ(s.position, 100);
  g.request(goTo(0));
  settled(g);
  g.request(goTo(100));  // the next close meets the item again
  s = settled(g);
  EXPECT_EQ(s.object, GripperObjectStatus::StoppedClosing);
  EXPECT_THROW(g.emptyNextGrasps(-1), std::invalid_argument);
}

TEST(EmulatedGripper, RepeatedRequestDoesNotRestartAndRequestsAreCounted) {
  EmulatedGripper g(EmulatedGripper::Options{kFast});
  const auto before = g.requestsServed();
  activate(g);
  g.request(goTo(100));
  settled(g);
  g.request(goTo(100));  // the same request again: the fingers stay on the item
  EXPECT_EQ(g.status().object, GripperObjectStatus::StoppedClosing);
  EXPECT_EQ(g.requestsServed(), before + 4);
  EXPECT_GT(g.statusReads(), 0u);
  EXPECT_EQ(g.lastRequest(), goTo(100));
}

}  // namespace
}  // namespace busboy
