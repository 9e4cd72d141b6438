// The clearing run on the simulated cell: Auto, Step and Approve with Skip; pause in the middle
// of a move and resume; abort in the middle of a move; controls refused in the wrong state;
// controls and reads from other threads while moves run.
#include "run/clearing_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "run_test_support.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/kinematic_time_model.h"
#include "sim/time_model_cost.h"

namespace busboy {
namespace {

using test::reaches;
using ::testing::HasSubstr;

TableState twoCupsApart() {
  return TableState(TableSize{},
                    {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, -0.15, 0.0, 0.0}}},
                     Stack{{Item{"cup-2", Kind::Cup, UtensilVariant::None, 0.15, 0.05, 0.0}}}});
}

// Waits until the first action's first step is done and the arm is moving in a later one.
bool armMovesPastTheFirstStep(const ClearingRun& run, const test::Recorder& recorder,
                              SimulatedCell& cell) {
  if (!run.waitUntil(
          [&](const RunSnapshot& s) {
            return s.state == RunState::Executing && recorder.stepCount() >= 1;
          },
          test::kWait)) {
    return false;
  }
  for (int i = 0; i < 50000; ++i) {
    if (cell.arm()->state().moving) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return false;
}

TEST(ClearingRun, AutoClearsTheTableLikeTheTimeModelSays) {
  const TableState scene = generateScene(Tier::One, 4);
  const auto policy = makePolicy("stack");
  auto cell = test::deviceCell(scene, 4);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 4));
  test::Recorder recorder;
  run.addObserver(recorder);
  const RunMetrics m = run.run();
  EXPECT_EQ(run.state(), RunState::Done);
  EXPECT_TRUE(m.cleared);
  EXPECT_EQ(m.binned, 12);
  EXPECT_EQ(m.failures, 0);
  EXPECT_EQ(static_cast<int>(m.records.size()), m.actions);
  EXPECT_DOUBLE_EQ(m.opt, static_cast<double>(m.binned) / m.trips);
  // The states follow the loop: perceive, decide, execute, ..., perceive, done.
  const std::vector<RunState> states = recorder.states();
  ASSERT_GE(states.size(), 4u);
  EXPECT_EQ(states.front(), RunState::Perceiving);
  EXPECT_EQ(states.back(), RunState::Done);
  EXPECT_EQ(std::count(states.begin(), states.end(), RunState::Executing), m.actions);
  const auto transitions = recorder.transitions();
  for (std::size_t i = 1; i < transitions.size(); ++i) {
    EXPECT_EQ(transitions[i].from, transitions[i - 1].to);
    EXPECT_GE(transitions[i].at, transitions[i - 1].at);
  }
  // The same episode timed by the kinematic model, seeing the truth: the same table, to the digit.
  const KinematicTimeModel time_model(test::cellMotion(), KinematicTimeModel::Parameters{});
  const RunMetrics direct = runEpisode(scene, *policy, test::exactWorld(), time_model, 4);
  EXPECT_EQ(m.trips, direct.trips);
  EXPECT_EQ(m.actions, direct.actions);
  EXPECT_NEAR(m.time_s, direct.time_s, 1e-6);
}

TEST(ClearingRun, PredictedAgainstMeasuredTimeIsRecorded) {
  const TableState scene = generateScene(Tier::Cups0, 2);
  const auto policy = makePolicy("pull");
  auto cell = test::deviceCell(scene, 2);
  const KinematicTimeModel time_model(test::cellMotion(), KinematicTimeModel::Parameters{});
  const TimeModelCost predictor(time_model, defaultPlanningModel(), NoiseModel::off());
  RunSettings settings = test::settingsFor(RunMode::Auto, 2);
  settings.predictor = &predictor;
  ClearingRun run(*cell, *policy, settings);
  const RunMetrics m = run.run();
  ASSERT_FALSE(m.records.empty());
  for (const ActionRecord& r : m.records) {
    ASSERT_TRUE(r.predicted_s.has_value());
    EXPECT_NEAR(*r.predicted_s, r.measured_s, 1e-6);  // the devices do what the model times
    EXPECT_EQ(r.how, DecidedBy::Auto);
    EXPECT_TRUE(r.execution.succeeded());
  }
}

TEST(ClearingRun, StepModeExecutesOneActionPerNext) {
  const TableState scene = generateScene(Tier::One, 6);
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(scene, 6);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Step));
  std::jthread engine([&] { (void)run.run(); });
  for (int n = 1; n <= 3; ++n) {
    ASSERT_TRUE(reaches(run, RunState::AwaitingOperator));
    const RunSnapshot s = run.snapshot();
    EXPECT_EQ(s.metrics.actions, n - 1);
    ASSERT_TRUE(s.offered.has_value());
    EXPECT_THAT(s.offered->reason, HasSubstr("random"));
    // Controls of the other modes are refused, naming why.
    EXPECT_THAT(run.approve().reason, HasSubstr("approve: the run is in step mode"));
    EXPECT_THAT(run.acknowledge().reason, HasSubstr("not faulted"));
    ASSERT_TRUE(run.next().ok());
    ASSERT_TRUE(run.waitUntil([&](const RunSnapshot& now) { return now.metrics.actions == n; },
                              test::kWait));
  }
  ASSERT_TRUE(reaches(run, RunState::AwaitingOperator));
  ASSERT_TRUE(run.abort().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Aborted);
  const RunMetrics m = run.snapshot().metrics;
  EXPECT_EQ(m.actions, 3);
  ASSERT_EQ(m.records.size(), 3u);
  for (const ActionRecord& r : m.records) EXPECT_EQ(r.how, DecidedBy::Stepped);
  EXPECT_EQ(m.binned, 3);
  EXPECT_EQ(m.left_on_table, 9);
  EXPECT_THAT(run.abort().reason, HasSubstr("abort: the run is aborted"));
}

TEST(ClearingRun, ApproveModeWithASkipOffersAnotherActionAndRecordsTheSkip) {
  const TableState scene = generateScene(Tier::One, 8);
  const auto policy = makePolicy("consolidate");
  auto cell = test::deviceCell(scene, 8);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Approve));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::AwaitingOperator));
  const Decision first = *run.snapshot().offered;
  EXPECT_THAT(run.next().reason, HasSubstr("next: the run is in approve mode"));
  ASSERT_TRUE(run.skip().ok());
  ASSERT_TRUE(run.waitUntil(
      [&](const RunSnapshot& s) {
        return s.state == RunState::AwaitingOperator && s.metrics.skipped.size() == 1;
      },
      test::kWait));
  const Decision second = *run.snapshot().offered;
  EXPECT_NE(choiceKey(second.action), choiceKey(first.action));
  ASSERT_TRUE(run.approve().ok());
  ASSERT_TRUE(run.waitUntil(
      [&](const RunSnapshot& s) {
        return s.state == RunState::AwaitingOperator && s.metrics.actions == 1;
      },
      test::kWait));
  ASSERT_TRUE(run.setMode(RunMode::Auto).ok());  // the rest on its own
  engine.join();
  EXPECT_EQ(run.state(), RunState::Done);
  const RunMetrics m = run.snapshot().metrics;
  ASSERT_EQ(m.skipped.size(), 1u);
  EXPECT_EQ(m.skipped[0].index, 0);
  EXPECT_EQ(m.skipped[0].decision.action, first.action);
  ASSERT_FALSE(m.records.empty());
  EXPECT_EQ(m.records[0].how, DecidedBy::Approved);
  EXPECT_EQ(m.records[0].decision.action, second.action);
  EXPECT_TRUE(m.cleared);
}

// Paced to a twentieth of real time, pause while the arm moves: it holds, the run is Paused,
// and after resume the run ends exactly as one that was never paused.
TEST(ClearingRun, PauseMidMoveThenResumeEndsAsWithoutThePause) {
  const auto policy = makePolicy("pull");
  auto plain_cell = test::deviceCell(twoCupsApart(), 5);
  ClearingRun plain(*plain_cell, *policy, test::settingsFor(RunMode::Auto, 5));
  const RunMetrics unpaused = plain.run();

  auto cell = test::deviceCell(twoCupsApart(), 5, 0.05);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 5));
  test::Recorder recorder;
  run.addObserver(recorder);
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(armMovesPastTheFirstStep(run, recorder, *cell));
  ASSERT_TRUE(run.pause().ok());
  ASSERT_TRUE(reaches(run, RunState::Paused));
  const ArmState held = cell->arm()->state();
  EXPECT_FALSE(held.moving);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(cell->arm()->state().joints, held.joints);  // it holds
  EXPECT_EQ(run.state(), RunState::Paused);
  ASSERT_TRUE(run.resume().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Done);
  const RunMetrics paused = run.snapshot().metrics;
  EXPECT_EQ(paused.actions, unpaused.actions);
  EXPECT_EQ(paused.trips, unpaused.trips);
  EXPECT_EQ(paused.binned, unpaused.binned);
  EXPECT_TRUE(paused.cleared);
  ASSERT_EQ(paused.records.size(), unpaused.records.size());
  for (std::size_t i = 0; i < paused.records.size(); ++i) {
    EXPECT_EQ(paused.records[i].decision.action, unpaused.records[i].decision.action);
    EXPECT_EQ(paused.records[i].effects.world_after, unpaused.records[i].effects.world_after);
  }
  const std::vector<RunState> states = recorder.states();
  const auto at = std::find(states.begin(), states.end(), RunState::Paused);
  ASSERT_NE(at, states.end());
  EXPECT_EQ(*std::next(at), RunState::Executing);  // resumed into the interrupted action
}

TEST(ClearingRun, AbortMidMoveStopsTheArmAndRecordsTheAbortedAction) {
  const auto policy = makePolicy("pull");
  auto cell = test::deviceCell(twoCupsApart(), 5, 0.05);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 5));
  test::Recorder recorder;
  run.addObserver(recorder);
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(armMovesPastTheFirstStep(run, recorder, *cell));
  ASSERT_TRUE(run.abort().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Aborted);
  EXPECT_FALSE(cell->arm()->state().moving);
  const RunMetrics m = run.snapshot().metrics;
  ASSERT_EQ(m.records.size(), 1u);
  EXPECT_EQ(m.records[0].execution.status, ExecutionStatus::Cancelled);
  EXPECT_LT(m.records[0].execution.steps_done, m.records[0].execution.steps);
  EXPECT_EQ(m.binned, 0);
  EXPECT_EQ(m.left_on_table, 2);
  EXPECT_FALSE(m.cleared);
}

TEST(ClearingRun, PauseBetweenActionsHoldsBeforeTheNextStage) {
  const auto policy = makePolicy("random");
  auto cell = test::deviceCell(twoCupsApart(), 5);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Step, 5));
  std::jthread engine([&] { (void)run.run(); });
  ASSERT_TRUE(reaches(run, RunState::AwaitingOperator));
  ASSERT_TRUE(run.pause().ok());
  ASSERT_TRUE(reaches(run, RunState::Paused));
  EXPECT_THAT(run.next().reason, HasSubstr("next: the run is paused"));
  EXPECT_THAT(run.pause().reason, HasSubstr("pause: the run is paused"));
  ASSERT_TRUE(run.resume().ok());
  ASSERT_TRUE(reaches(run, RunState::AwaitingOperator));
  ASSERT_TRUE(run.abort().ok());
  engine.join();
  EXPECT_EQ(run.state(), RunState::Aborted);
  EXPECT_EQ(run.snapshot().metrics.actions, 0);
}

// Other threads read the state and the snapshot, move the speed slider and pause and resume
// while an Auto run's moves go on; the run still ends cleared.
TEST(ClearingRun, ControlsFromOtherThreadsWhileMovesRun) {
  const auto policy = makePolicy("stack");
  auto cell = test::deviceCell(twoCupsApart(), 7, 0.02);
  ClearingRun run(*cell, *policy, test::settingsFor(RunMode::Auto, 7));
  std::jthread engine([&] { (void)run.run(); });
  std::jthread reader([&] {
    for (int i = 0; i < 20000 && !isFinal(run.state()); ++i) {
      const RunSnapshot s = run.snapshot();
      EXPECT_LE(s.metrics.binned, 2);
      (void)cell->arm()->state();
      (void)cell->gripper()->state();
    }
  });
  std::jthread operator_thread([&] {
    for (int i = 0; i < 40 && !isFinal(run.state()); ++i) {
      (void)run.setSpeedFraction(i % 2 == 0 ? 0.5 : 1.0);
      if (run.pause().ok()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        while (!run.resume().ok() && !isFinal(run.state())) std::this_thread::yield();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    while (!isFinal(run.state()) && run.state() == RunState::Paused) (void)run.resume();
  });
  operator_thread.join();
  ASSERT_TRUE(run.waitUntil([](const RunSnapshot& s) { return isFinal(s.state); }, test::kWait));
  engine.join();
  EXPECT_EQ(run.state(), RunState::Done);
  EXPECT_TRUE(run.snapshot().metrics.cleared);
  EXPECT_THAT(run.setSpeedFraction(2.0).reason, HasSubstr("speed"));
}

}  // namespace
}  // namespace busboy
