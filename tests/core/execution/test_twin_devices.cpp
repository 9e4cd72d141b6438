// The twin's simulated arm and gripper, and whole episodes run through them and the executor.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/kinematic_time_model.h"
#include "simulated_devices.h"
#include "twin_runner.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const CellMotion> cellMotion() {
  static const auto m = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  return m;
}

TEST(SimulatedGripper, MustBeActivatedAndChecksItsCommands) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedGripper gripper(0.085, 0.1, clock);
  EXPECT_EQ(gripper.moveTo(0.01, 0.1, 50.0).status, DeviceStatus::NotReady);
  ASSERT_TRUE(gripper.activate());
  EXPECT_EQ(gripper.moveTo(0.2, 0.1, 50.0).status, DeviceStatus::InvalidCommand);
  EXPECT_THAT(gripper.moveTo(-0.01, 0.1, 50.0).message, HasSubstr("outside 0 to 0.085 m"));
  ASSERT_TRUE(gripper.moveTo(0.006, 0.1, 50.0));
  EXPECT_TRUE(gripper.objectDetected());
  EXPECT_NEAR(clock->now(), (0.085 - 0.006) / 0.1 + 0.1, 1e-12);
  ASSERT_TRUE(gripper.moveTo(0.085, 0.1, 50.0, /*wait=*/false));
  EXPECT_FALSE(gripper.objectDetected());
  EXPECT_NEAR(clock->now(), (0.085 - 0.006) / 0.1 + 0.1, 1e-12);  // no time while the arm moves
}

TEST(SimulatedArm, MovesInSimulatedTimeAndReportsFaults) {
  auto clock = std::make_shared<SimulatedClock>();
  SimulatedArm arm(defaultCellRobot(), cellMotion()->home(), clock);
  JointVector target = cellMotion()->home();
  target[0] += 1.0;
  ASSERT_TRUE(arm.moveJoints(target, 1.4, 1.05));
  EXPECT_NEAR(clock->now(), 1.0 / 1.05 + 1.05 / 1.4, 1e-12);
  EXPECT_EQ(arm.joints(), target);
  Eigen::Isometry3d far = arm.toolPose();
  far.translation().x() += 2.0;
  const DeviceResult unreachable = arm.moveLinear(far, 1.2, 0.25);
  EXPECT_EQ(unreachable.status, DeviceStatus::InvalidCommand);
  EXPECT_THAT(unreachable.message, HasSubstr("unreachable"));
  arm.injectFault(DeviceStatus::ProtectiveStop);
  EXPECT_EQ(arm.moveJoints(cellMotion()->home(), 1.4, 1.05).status, DeviceStatus::ProtectiveStop);
}

// An episode through the devices clears the table into the bin, and with noise off takes exactly
// the time the kinematic time model predicts for the same actions.
TEST(TwinRunner, EpisodeThroughTheDevicesClearsTheTableAsTheTimeModelSays) {
  const PlanningModel& model = defaultPlanningModel();
  const OutcomeSimulator simulator(model, NoiseModel::off());
  const KinematicTimeModel::Parameters overheads;
  const KinematicTimeModel time_model(cellMotion(), overheads);
  for (const char* name : {"random", "pull", "stack"}) {
    for (const Tier tier : {Tier::One, Tier::Two}) {
      const TableState scene = generateScene(tier, 11);
      const auto policy = makePolicy(name, model);
      TwinRunner twin(cellMotion(), overheads);
      const EpisodeResult on_devices = runEpisode(scene, *policy, simulator, twin, 5);
      const EpisodeResult direct = runEpisode(scene, *policy, simulator, time_model, 5);
      EXPECT_TRUE(on_devices.cleared) << name;
      EXPECT_EQ(on_devices.binned, static_cast<int>(scene.itemCount())) << name;
      EXPECT_EQ(on_devices.trips, direct.trips) << name;
      EXPECT_NEAR(on_devices.time_s, direct.time_s, 1e-6) << name << " tier " << toString(tier);
      EXPECT_GT(twin.now(), 0.0);
      // The arm is back home above the bin after the last trip.
      const Eigen::Vector3d tool = twin.arm().toolPose().translation();
      EXPECT_NEAR((tool - cellMotion()->binDropPose().translation()).norm(), 0.0, 1e-6) << name;
    }
  }
}

TEST(TwinRunner, AFaultStopsTheEpisodeWithTheReason) {
  const PlanningModel& model = defaultPlanningModel();
  const OutcomeSimulator simulator(model, NoiseModel::off());
  TwinRunner twin(cellMotion(), KinematicTimeModel::Parameters{});
  twin.arm().injectFault(DeviceStatus::ProtectiveStop);
  const auto policy = makePolicy("stack", model);
  try {
    (void)runEpisode(generateScene(Tier::One, 2), *policy, simulator, twin, 1);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("protective stop"));
    EXPECT_THAT(e.what(), HasSubstr("approach"));
  }
}

}  // namespace
}  // namespace busboy
