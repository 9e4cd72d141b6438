// CellMotion::time, the motion's duration without its trajectories, with the moves it has
// planned remembered (execution/move_memo.h): the same figure as expand's to the bit, or the
// same refusal, however often an action is timed and from however many threads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "execution/cell_motion.h"
#include "execution/move_memo.h"
#include "kinematics/robot_model.h"
#include "planning/action_cost.h"
#include "planning/nominal_outcome.h"
#include "planning/planning_model.h"
#include "planning/trip_candidates.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

// Every action of every candidate trip of some Tier 1 and Tier 2 tables, each with the state it
// is executed in: grasps, pulls, stacks and both compounds, from all over the table.
struct Timed {
  Action action;
  TableState before;
};
std::vector<Timed> candidateActions() {
  const TripCountCost cost;
  std::vector<Timed> out;
  for (const Tier tier : {Tier::One, Tier::Two}) {
    const TableState scene = generateScene(tier, 4);
    const StackSet stacks = allStacks(scene.stacks().size());
    for (const TripCandidate& c :
         tripCandidates(scene, defaultPlanningModel(), cost, CandidateOptions{})) {
      // Not a trip of a stack's rest, which waits for its top part (a bit beyond the stacks'):
      // it goes from the table without that top (CandidateOptions::part_grasps).
      if ((c.blocked_by & ~stacks) != 0) continue;
      TableState at = scene;
      for (const Action& a : c.actions) {
        out.push_back({a, at});
        at = applyNominal(at, a);
      }
    }
  }
  return out;
}

void expectSameAsExpand(const CellMotion& motion, const std::vector<Timed>& actions,
                        const std::string& pass) {
  for (const Timed& t : actions) {
    const Result<MotionPlan> plan = motion.expand(t.action, t.before);
    const Result<MotionTiming> timed = motion.time(t.action, t.before);
    ASSERT_EQ(timed.ok(), plan.ok()) << pass << ": " << describe(t.action);
    if (!plan) {
      EXPECT_EQ(timed.reason, plan.reason) << pass;
      continue;
    }
    EXPECT_EQ(timed->duration, plan->duration) << pass << ": " << describe(t.action);
    EXPECT_EQ(timed->bin_trips, plan->bin_trips) << pass << ": " << describe(t.action);
  }
}

TEST(CellMotionTime, IsExpandsDurationToTheBitFirstAndFromMemory) {
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const std::vector<Timed> actions = candidateActions();
  ASSERT_GT(actions.size(), 500u);
  expectSameAsExpand(motion, actions, "first");
  expectSameAsExpand(motion, actions, "remembered");
}

TEST(CellMotionTime, AnUnreachableMoveIsRefusedWithExpandsReasonEveryTime) {
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const TableState state(TableSize{},
                         {Stack{{Item{"cup-1", Kind::Cup, UtensilVariant::None, 0.1, 0.0, 0.0}}}});
  const Action far{Grasp{{"cup-1"}, GraspPose{{2.0, 0.0, 0.075}, 0.0}}};
  const Result<MotionPlan> plan = motion.expand(far, state);
  ASSERT_FALSE(plan.ok());
  for (int k = 0; k < 2; ++k) {
    const Result<MotionTiming> timed = motion.time(far, state);
    ASSERT_FALSE(timed.ok());
    EXPECT_EQ(timed.reason, plan.reason);
    EXPECT_THAT(timed.reason, ::testing::StartsWith("approach"));
  }
}

TEST(CellMotionTime, ThreadsSharingTheMemoGetExpandsDurations) {
  const CellMotion motion(defaultCellRobot(), defaultCell());
  const std::vector<Timed> actions = candidateActions();
  std::vector<double> expected;
  for (const Timed& t : actions) {
    const Result<MotionPlan> plan = motion.expand(t.action, t.before);
    expected.push_back(plan ? plan->duration : -1.0);
  }
  std::vector<std::vector<double>> got(2);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < got.size(); ++k) {
    threads.emplace_back([&, k] {
      for (const Timed& t : actions) {
        const Result<MotionTiming> timed = motion.time(t.action, t.before);
        got[k].push_back(timed ? timed->duration : -1.0);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(got[0], expected);
  EXPECT_EQ(got[1], expected);
}

TEST(MoveMemo, KeysCompareBitForBit) {
  const JointVector q{0.1, -1.2, 1.3, -1.6, -1.57, 0.0};
  const JointVector negative_zero{0.1, -1.2, 1.3, -1.6, -1.57, -0.0};
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const MoveKey a('L', q, pose, pose);
  EXPECT_EQ(a, MoveKey('L', q, pose, pose));
  EXPECT_EQ(MoveKeyHash{}(a), MoveKeyHash{}(MoveKey('L', q, pose, pose)));
  EXPECT_NE(a, MoveKey('J', q, pose, pose));
  // -0.0 == 0.0 as numbers, but a key is its bits: at worst a move is planned again.
  EXPECT_NE(a, MoveKey('L', negative_zero, pose, pose));
}

TEST(MoveMemo, NeverHoldsMoreThanItsBoundAndKeepsWhatItWasJustTold) {
  MoveMemo memo;
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::size_t most = 0;
  bool emptied = false;  // some shard filled up and started afresh
  for (std::size_t k = 0; k < 2 * MoveMemo::kMaxMoves; ++k) {
    const double seconds = static_cast<double>(k);
    const JointVector q{seconds, 0, 0, 0, 0, 0};
    memo.remember(MoveKey('J', q, pose, pose), MoveOutcome{true, seconds, q, {}});
    if (k % 1024 != 0) continue;
    const std::size_t now = memo.size();
    emptied = emptied || now < most;
    most = std::max(most, now);
    const auto found = memo.find(MoveKey('J', q, pose, pose));
    ASSERT_TRUE(found.has_value()) << "move " << k;
    EXPECT_EQ(found->duration, seconds);
  }
  EXPECT_LE(most, MoveMemo::kMaxMoves);
  EXPECT_GT(most, MoveMemo::kMaxMoves / 2);
  EXPECT_TRUE(emptied);
}

}  // namespace
}  // namespace busboy
