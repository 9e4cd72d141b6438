// Faults: a protective stop, an emergency stop and a lost connection injected into the
// simulated arm in the middle of a move, and a camera that times out, each leave the run
// Faulted with a message naming the device and the step, until the operator acknowledges; in
// batch (no operator) the run ends on the fault.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "run_test_support.h"
#include "sim/episode.h"

namespace busboy {
namespace {

using test::reaches;
using ::testing::HasSubstr;

TableState oneCup() {
  return TableState(TableSize{},
                    {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, 0.10, 0.05, 0.0}}}});
}

struct FaultCase {
  DeviceStatus status;
  const char* words;
};

class ArmFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(ArmFaults, LeaveTheRunFaultedUntilAcknowledged) {
  const FaultCase c = GetParam();
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(oneCup(), 1);
  // 1.5 simulated seconds into the first action: past the approach, in the descent.
  cell->simulatedArm()->injectFault(c.status, 1.5);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 1));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::Faulted));
  const RunSnapshot s = run.snapshot();
  ASSERT_TRUE(s.fault.has_value());
  EXPECT_THAT(*s.fault, HasSubstr(std::string("arm: ") + c.words));
  EXPECT_THAT(*s.fault, HasSubstr("action 1, step '"));
  ASSERT_EQ(s.metrics.records.size(), 1u);
  EXPECT_EQ(s.metrics.records[0].execution.status, ExecutionStatus::Aborted);
  ASSERT_TRUE(s.metrics.records[0].execution.fault.has_value());
  EXPECT_EQ(s.metrics.records[0].execution.fault->status, c.status);
  // It never leaves Faulted by itself, and refuses what does not fit.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(run.state(), RunState::Faulted);
  EXPECT_THAT(run.resume().reason, HasSubstr("resume: the run is faulted"));
  EXPECT_THAT(run.pause().reason, HasSubstr("pause: the run is faulted"));
  if (c.status == DeviceStatus::EmergencyStop) {
    // Acknowledged while the button is still pressed: the fault stays, and says why.
    ASSERT_TRUE(run.acknowledge().ok());
    ASSERT_TRUE(run.waitUntil(
        [&](const RunSnapshot& now) {
          return now.fault && now.fault->find("still pressed") != std::string::npos;
        },
        test::kWait));
    EXPECT_EQ(run.state(), RunState::Faulted);
    cell->simulatedArm()->releaseEmergencyStop();
  }
  ASSERT_TRUE(run.acknowledge().ok());
  ASSERT_TRUE(reaches(run, RunState::Paused));
  EXPECT_FALSE(run.snapshot().fault.has_value());
  ASSERT_TRUE(run.resume().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Done);
  const RunMetrics m = run.snapshot().metrics;
  EXPECT_TRUE(m.cleared);  // after the fault the table was perceived again and cleared
  EXPECT_EQ(m.actions, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Run, ArmFaults,
    ::testing::Values(FaultCase{DeviceStatus::ProtectiveStop, "protective stop"},
                      FaultCase{DeviceStatus::EmergencyStop, "emergency stop"},
                      FaultCase{DeviceStatus::ConnectionLost, "connection lost"}));

TEST(RunFaults, TheFaultNamesTheStepItStruckIn) {
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(oneCup(), 1);
  cell->simulatedArm()->injectFault(DeviceStatus::ProtectiveStop, 1.5);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 1));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::Faulted));
  const ExecutionResult e = run.snapshot().metrics.records.at(0).execution;
  ASSERT_TRUE(e.stopped_at.has_value());
  EXPECT_FALSE(e.step.empty());
  EXPECT_THAT(*run.snapshot().fault, HasSubstr("step '" + e.step + "'"));
  ASSERT_TRUE(run.abort().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Aborted);
}

TEST(RunFaults, AGripperFaultStopsTheAction) {
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(oneCup(), 1);
  cell->simulatedGripper()->injectFault("finger obstructed");
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 1));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::Faulted));
  EXPECT_THAT(*run.snapshot().fault, HasSubstr("gripper: fault: finger obstructed"));
  ASSERT_TRUE(run.acknowledge().ok());
  ASSERT_TRUE(reaches(run, RunState::Paused));
  ASSERT_TRUE(run.resume().ok());
  engine.join();
  EXPECT_TRUE(run.snapshot().metrics.cleared);
}

// A camera that stops answering, then (after the operator's acknowledge) shows an empty table.
class StallingCamera final : public Camera {
 public:
  CameraIntrinsics intrinsics() const override { return {}; }
  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) override {
    if (stalled_)
      return DeviceResult::failed(DeviceStatus::Timeout,
                                  "no frame within " + std::to_string(timeout.count()) + " ms");
    frame.intrinsics = {};
    frame.camera_to_table = overheadCameraPose();
    const std::size_t pixels =
        static_cast<std::size_t>(frame.intrinsics.width) * frame.intrinsics.height;
    frame.color.assign(3 * pixels, 240);
    frame.depth_mm.assign(pixels, 830);  // the bare table top, 0.83 m below
    frame.captured_at = std::chrono::steady_clock::now();
    return DeviceResult::ok();
  }
  DeviceStatus status() const override {
    return stalled_ ? DeviceStatus::Timeout : DeviceStatus::Ok;
  }
  DeviceResult resetFault() override {
    stalled_ = false;
    return DeviceResult::ok();
  }

 private:
  std::atomic<bool> stalled_{true};
};

TEST(RunFaults, ACaptureTimeoutFaultsTheRunUntilAcknowledged) {
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(oneCup(), 1, 0.0, std::make_shared<StallingCamera>());
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 1));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::Faulted));
  EXPECT_THAT(*run.snapshot().fault, HasSubstr("camera: timed out: no frame within 2000 ms"));
  EXPECT_THAT(*run.snapshot().fault, HasSubstr("perceiving before action 1"));
  ASSERT_TRUE(run.acknowledge().ok());
  ASSERT_TRUE(reaches(run, RunState::Paused));
  ASSERT_TRUE(run.resume().ok());
  engine.join();
  // It sees an empty table now: done, with the cup it could not see left behind.
  EXPECT_EQ(run.state(), RunState::Done);
  EXPECT_EQ(run.snapshot().metrics.left_on_table, 1);
  ASSERT_NE(run.snapshot().sighting, nullptr);
  EXPECT_NE(run.snapshot().sighting->frame, nullptr);
}

TEST(RunFaults, InBatchAFaultEndsTheEpisodeWithItsMessage) {
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(oneCup(), 1);
  cell->simulatedArm()->injectFault(DeviceStatus::ProtectiveStop);
  try {
    (void)runEpisode(*cell, *policy, defaultPlanningModel(), 1);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("arm: protective stop"));
    EXPECT_THAT(e.what(), HasSubstr("step 'approach'"));
  }
}

}  // namespace
}  // namespace busboy
