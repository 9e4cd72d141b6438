// What the console shows for every run state: the buttons enabled exactly where the run takes
// the control, the fault banner until acknowledged, the action on offer, the plan, the timeline.
#include "run_presenter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planning/grasp_candidates.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

RunSnapshot snapshotIn(RunState state, RunMode mode) {
  RunSnapshot s;
  s.state = state;
  s.mode = mode;
  return s;
}

TEST(RunPresenter, BeforeAnyRunOnlyStartIsEnabled) {
  const RunPresentation p = present(std::nullopt);
  EXPECT_TRUE(p.buttons.start);
  EXPECT_FALSE(p.buttons.next || p.buttons.approve || p.buttons.skip || p.buttons.pause_resume ||
               p.buttons.abort || p.buttons.acknowledge);
  EXPECT_THAT(p.state_line, HasSubstr("press Start"));
  EXPECT_FALSE(p.banner.has_value());
}

// Every state in every mode: each button is enabled exactly when the run would take its control.
TEST(RunPresenter, ButtonsFollowWhatTheRunAccepts) {
  for (const RunState state : kAllRunStates) {
    for (const RunMode mode : {RunMode::Step, RunMode::Approve, RunMode::Auto}) {
      const RunSnapshot s = snapshotIn(state, mode);
      const RunPresentation p = present(s);
      const auto ok = [&](RunControl c) { return controlAllowed(c, state, mode, false).ok(); };
      const std::string what = std::string(toString(state)) + " in " + std::string(toString(mode));
      EXPECT_EQ(p.buttons.next, ok(RunControl::Next)) << what;
      EXPECT_EQ(p.buttons.approve, ok(RunControl::Approve)) << what;
      EXPECT_EQ(p.buttons.skip, ok(RunControl::Skip)) << what;
      EXPECT_EQ(p.buttons.pause_resume, ok(RunControl::Pause) || ok(RunControl::Resume)) << what;
      EXPECT_EQ(p.buttons.pause_resume_label, state == RunState::Paused ? "Resume" : "Pause")
          << what;
      EXPECT_EQ(p.buttons.abort, ok(RunControl::Abort)) << what;
      EXPECT_EQ(p.buttons.acknowledge, state == RunState::Faulted) << what;
      EXPECT_EQ(p.buttons.start, isFinal(state)) << what;
      EXPECT_EQ(p.banner.has_value(), state == RunState::Faulted) << what;
      EXPECT_FALSE(p.state_line.empty()) << what;
    }
  }
}

TEST(RunPresenter, APendingPauseOffersResume) {
  RunSnapshot s = snapshotIn(RunState::Deciding, RunMode::Auto);
  s.pause_pending = true;
  const RunPresentation p = present(s);
  EXPECT_TRUE(p.buttons.pause_resume);
  EXPECT_EQ(p.buttons.pause_resume_label, "Resume");
}

TEST(RunPresenter, TheBannerSaysWhatHappenedAndWhatToDo) {
  RunSnapshot s = snapshotIn(RunState::Faulted, RunMode::Auto);
  s.fault = "arm: protective stop: collision (action 2, step 'descend')";
  const RunPresentation p = present(s);
  ASSERT_TRUE(p.banner.has_value());
  EXPECT_THAT(*p.banner, HasSubstr("arm: protective stop"));
  EXPECT_THAT(*p.banner, HasSubstr("step 'descend'"));
  EXPECT_THAT(*p.banner, HasSubstr("until you acknowledge"));
  EXPECT_TRUE(p.buttons.acknowledge);
  EXPECT_FALSE(p.buttons.pause_resume);
}

TEST(RunPresenter, TheOfferTheStepAndThePlanInWords) {
  const TableState scene = generateScene(Tier::One, 2);
  const Grasp g = makeSingleGrasp(scene, {0, 0}, 0.0, defaultPlanningModel());
  auto plan = std::make_shared<Plan>();
  plan->steps.push_back(PlanStep{g, ActionEstimate{10.0, 0.0, 10.5}, {scene.stack(0).bottom().id}});
  plan->steps.push_back(PlanStep{g, ActionEstimate{11.0, 0.0, 11.0}, {}});
  plan->expected_seconds = 21.5;
  plan->trips = 2;
  plan->exact = true;
  RunSnapshot s = snapshotIn(RunState::Executing, RunMode::Step);
  s.offered = Decision{g, "consolidate: grasp of 1 item(s)", plan};
  s.predicted_s = 10.04;
  s.step = "descend";
  s.metrics.actions = 2;
  const RunPresentation p = present(s);
  EXPECT_EQ(p.state_line, "Executing action 3: descend");
  EXPECT_EQ(p.offered, describe(Action{g}));
  EXPECT_EQ(p.reason, "consolidate: grasp of 1 item(s)");
  EXPECT_EQ(p.predicted, "predicted 10.0 s");
  ASSERT_EQ(p.plan.size(), 2u);
  EXPECT_EQ(p.plan[0].number, 1);
  EXPECT_EQ(p.plan[0].kind, "grasp");
  EXPECT_DOUBLE_EQ(p.plan[0].expected_s, 10.5);
  EXPECT_EQ(p.plan[0].binned, 1);
  EXPECT_EQ(p.plan_summary, "2 steps, 2 trips, 21.5 s expected (optimal)");
}

TEST(RunPresenter, MetricsAndTimeline) {
  RunSnapshot s = snapshotIn(RunState::AwaitingOperator, RunMode::Step);
  s.metrics.elapsed_s = 62.4;
  s.metrics.actions = 2;
  s.metrics.trips = 2;
  s.metrics.binned = 3;
  s.metrics.opt = 1.5;
  s.metrics.left_on_table = 9;
  const TableState scene = generateScene(Tier::One, 2);
  ActionRecord done;
  done.index = 0;
  done.decision =
      Decision{makeSingleGrasp(scene, {0, 0}, 0.0, defaultPlanningModel()), "r", nullptr};
  done.how = DecidedBy::Stepped;
  done.predicted_s = 9.0;
  done.measured_s = 9.5;
  ActionRecord empty = done;
  empty.index = 1;
  empty.execution.status = ExecutionStatus::Failed;
  empty.execution.empty_grasp = true;
  s.metrics.records = {done, empty};
  const RunPresentation p = present(s);
  EXPECT_EQ(p.metrics_line,
            "elapsed 1:02, 2 actions, 2 trips, 3 binned, OpT 1.50, 0 dropped, 9 left");
  ASSERT_EQ(p.timeline.size(), 2u);
  EXPECT_EQ(p.timeline[0].number, 1);
  EXPECT_EQ(p.timeline[0].decided_by, "stepped");
  EXPECT_EQ(p.timeline[0].outcome, "succeeded");
  EXPECT_EQ(p.timeline[1].outcome, "empty grasp");
  EXPECT_EQ(p.state_line, "Action 3 waits for Next");
}

TEST(RunPresenter, Durations) {
  EXPECT_EQ(formatDuration(0.0), "0:00");
  EXPECT_EQ(formatDuration(62.4), "1:02");
  EXPECT_EQ(formatDuration(3723.0), "1:02:03");
  EXPECT_EQ(formatDuration(-5.0), "0:00");
}

}  // namespace
}  // namespace busboy
