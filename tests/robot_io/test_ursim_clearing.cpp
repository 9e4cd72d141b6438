// A whole Tier 1 clearing through the real protocols: the run engine's actions carried out by
// the UR arm driver and the Robotiq driver against busboy's emulator on loopback, the table
// following what they carried out. It makes the same trips and the same OpT as the simulated
// cell's devices on the same table, policy and seeds.
#include <gtest/gtest.h>

#include <thread>

#include "emulator/emulated_gripper.h"
#include "planning/policy.h"
#include "robotiq/robotiq_gripper.h"
#include "robotiq/robotiq_socket_link.h"
#include "run/clearing_run.h"
#include "scenario/tiers.h"
#include "sim/simulated_cell.h"
#include "ur_rig.h"

namespace busboy {
namespace {

RunMetrics clear(Cell& cell, std::uint64_t seed) {
  const auto policy = makePolicy("pull");
  RunSettings s;
  s.mode = RunMode::Auto;
  s.seed = seed;
  s.rules = &defaultPlanningModel();
  s.faults = FaultHandling::EndRun;
  ClearingRun run(cell, *policy, s);
  return run.run();
}

TEST(UrsimClearing, ATier1TableClearsThroughTheProtocolsAsInTheSimulatedCell) {
  const std::uint64_t seed = 5;
  const TableState scene = generateScene(Tier::One, seed);
  const OutcomeSimulator world(defaultPlanningModel(), NoiseModel::off());

  SimulatedCellOptions simulated;
  simulated.motion = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  SimulatedCell reference(scene, world, seed, simulated);
  const RunMetrics expected = clear(reference, seed);
  ASSERT_TRUE(expected.cleared);

  test::UrRig rig(10.0);
  ASSERT_TRUE(rig.arm);
  auto link = RobotiqSocketLink::connect("127.0.0.1", rig.sim.ports().gripper);
  ASSERT_TRUE(link.result) << link.result.message;
  RobotiqGripper gripper(std::move(link.link));
  ASSERT_TRUE(gripper.activate());
  SimulatedCellOptions devices;
  devices.motion = std::make_shared<const CellMotion>(*rig.model, defaultCell());
  devices.devices_arm = rig.arm.get();
  devices.devices_gripper = &gripper;
  SimulatedCell through(scene, world, seed, devices);
  const RunMetrics got = clear(through, seed);

  for (const ActionRecord& r : got.records) {
    EXPECT_TRUE(r.execution.succeeded()) << "action " << r.index << ": " << r.execution.message;
  }
  EXPECT_TRUE(got.cleared) << (got.fault ? *got.fault : std::string());
  EXPECT_EQ(got.trips, expected.trips);
  EXPECT_EQ(got.binned, expected.binned);
  EXPECT_DOUBLE_EQ(got.opt, expected.opt);
  EXPECT_EQ(got.actions, expected.actions);
  EXPECT_GT(rig.arm->movesSent(), 4 * got.actions);  // every action was moves on the controller
  EXPECT_GT(rig.sim.gripper().requestsServed(), 0u);
}

}  // namespace
}  // namespace busboy
