// The least seconds an action of each kind can cost (ActionCost::leastSeconds), which the
// candidate builder prunes with before it plans and costs an action: every estimate is at or
// above it, and a cost that claims more than it estimates is caught with the action named.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "execution/cell_motion.h"
#include "planning/action_cost.h"
#include "planning/clearing_planner.h"
#include "planning/grasp_candidates.h"
#include "planning/trip_candidates.h"
#include "planning_costs.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using test::model;

constexpr ActionKind kEveryKind[] = {ActionKind::Grasp, ActionKind::Pull, ActionKind::Stack,
                                     ActionKind::PullGrasp, ActionKind::StackGrasp};

// The candidates findOptimum builds on a table the exact search solves, chained trips included.
CandidateOptions widest() {
  CandidateOptions o;
  o.build_only_when_cheaper = false;
  o.chain_only_when_cheaper = false;
  o.build_partners = static_cast<int>(kMaxPlannedStacks);
  return o;
}

TEST(CostBounds, EveryCandidateActionCostsAtLeastTheLeastOfItsKind) {
  const std::vector<const ActionCost*> costs{&test::simpleCost(false), &test::simpleCost(true),
                                             &test::kinematicCost(false),
                                             &test::kinematicCost(true), &test::farBinCost()};
  for (const ActionCost* cost : costs) {
    std::map<ActionKind, int> seen;
    for (const Tier tier : {Tier::One, Tier::Two}) {
      const TableState scene = generateScene(tier, 2);
      for (const TripCandidate& c : tripCandidates(scene, model(), *cost, widest())) {
        for (std::size_t a = 0; a < c.actions.size(); ++a) {
          const ActionKind kind = kindOf(c.actions[a]);
          ++seen[kind];
          EXPECT_GE(c.estimates[a].expected_seconds, cost->leastSeconds(kind))
              << cost->name() << ": " << describe(c.actions[a]);
        }
      }
    }
    // Every kind was checked, and the bounds are not the trivial 0.
    for (const ActionKind kind : kEveryKind) {
      EXPECT_GT(seen[kind], 0) << cost->name() << " kind " << static_cast<int>(kind);
      EXPECT_GT(cost->leastSeconds(kind), 0.0) << cost->name();
    }
  }
}

// The simple model's fixed durations, with no travel or drag: a single grasp costs exactly its
// kind's least.
TEST(CostBounds, TheSimpleModelsLeastIsItsFixedDurations) {
  const SimpleTimeModel::Parameters p;
  const SimpleTimeModel& time = test::simpleTime();
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::Grasp),
                   p.sense_and_plan_s + p.grasp_s + p.bin_round_trip_s);
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::Pull), p.sense_and_plan_s + p.pull_s);
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::Stack), p.sense_and_plan_s + p.stack_s);
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::StackGrasp),
                   p.sense_and_plan_s + p.stack_s + p.grasp_s + p.bin_round_trip_s);
  const TableState scene = test::loose({test::cup("cup-1", 0.1, 0.0)});
  const auto grasp = time.seconds(Action{makeSingleGrasp(scene, {0, 0}, 0.0, model())}, scene);
  ASSERT_TRUE(grasp);
  EXPECT_DOUBLE_EQ(*grasp, time.leastSeconds(ActionKind::Grasp));
}

TEST(CostBounds, TheKinematicModelsLeastIsItsOverheadsBinDelaysAndLeastMotion) {
  const KinematicTimeModel& time = test::farBinTime();
  const KinematicTimeModel::Parameters p = time.parameters();
  const double overheads = p.sensing_s + p.planning_s;
  const CellMotion& motion = time.motion();
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::Pull),
                   overheads + motion.leastDuration(ActionKind::Pull));
  EXPECT_DOUBLE_EQ(time.leastSeconds(ActionKind::PullGrasp),
                   overheads + 2.0 * p.bin_delay_s + motion.leastDuration(ActionKind::PullGrasp));
  EXPECT_DOUBLE_EQ(test::farBinCost().leastSeconds(ActionKind::Grasp),
                   overheads + 2.0 * p.bin_delay_s + motion.leastDuration(ActionKind::Grasp));
  // The design's bin stands 0.11 m beyond the table grown by its margin, so each way between
  // home and the table takes time: the leading joint turns by 0.11 m over the arm's levers.
  EXPECT_GT(motion.homeLegSeconds(), 0.2);
  // A compound action is its two parts less one way back home and out again.
  for (const auto& [compound, first] : {std::pair{ActionKind::PullGrasp, ActionKind::Pull},
                                        std::pair{ActionKind::StackGrasp, ActionKind::Stack}}) {
    EXPECT_NEAR(motion.leastDuration(compound),
                motion.leastDuration(first) + motion.leastDuration(ActionKind::Grasp) -
                    2.0 * motion.homeLegSeconds(),
                1e-12);
  }
}

// findOptimum's candidates leave out what the least time does without, but keep a trip for
// every set of stacks some trip takes (count_trips_too): the same least time and the same
// fewest trips as over every candidate.
TEST(CostBounds, TheOptimumsPrunedCandidatesKeepTheLeastTimeAndTheFewestTrips) {
  int pruned = 0;
  for (const Tier tier : {Tier::Utensils0, Tier::One, Tier::Two}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const TableState scene = generateScene(tier, seed);
      ASSERT_LE(static_cast<int>(scene.stacks().size()), PlannerOptions{}.exact_stack_limit);
      const Optimum optimum = findOptimum(scene, model(), test::kinematicCost(false));
      const std::vector<TripCandidate> every =
          tripCandidates(scene, model(), test::kinematicCost(false), widest());
      PlannerOptions fastest;
      fastest.objective = PlanObjective::ExpectedTime;
      PlannerOptions fewest;
      fewest.objective = PlanObjective::FewestTrips;
      const Plan least = planFromCandidates(scene, every, fastest);
      EXPECT_NEAR(optimum.fastest.expected_seconds, least.expected_seconds, 1e-9)
          << toString(tier) << " seed " << seed;
      EXPECT_EQ(optimum.fewest_trips.trips, planFromCandidates(scene, every, fewest).trips)
          << toString(tier) << " seed " << seed;
      CandidateOptions leaner = widest();
      leaner.least_time_only = true;
      leaner.count_trips_too = true;
      pruned +=
          tripCandidates(scene, model(), test::kinematicCost(false), leaner).size() < every.size()
              ? 1
              : 0;
    }
  }
  EXPECT_GT(pruned, 0);  // the pruning left something out
}

// The bound for one planned action, which the builder prunes with before it costs the action:
// the time model's seconds, at or below the estimate, equal to it with noise off.
TEST(CostBounds, AnActionsOwnLeastIsItsTimeAndAtMostItsEstimate) {
  const TableState scene = generateScene(Tier::One, 4);
  int checked = 0;
  for (const bool noise : {false, true}) {
    const ActionCost& cost = test::kinematicCost(noise);
    for (const TripCandidate& c : tripCandidates(scene, model(), cost, widest())) {
      if (c.actions.size() != 1) continue;  // costed in the observed state
      const double least = cost.leastSecondsOf(c.actions[0], scene);
      EXPECT_GE(least, cost.leastSeconds(kindOf(c.actions[0])) - 1e-9);
      if (noise) {
        EXPECT_LE(least, c.expected_seconds + 1e-9) << describe(c.actions[0]);
      } else {
        EXPECT_DOUBLE_EQ(least, c.expected_seconds) << describe(c.actions[0]);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(CostBounds, TheTripCountsLeastIsWhatItCharges) {
  const TripCountCost cost;
  const TableState scene = test::loose({test::cup("cup-1", 0.0, 0.0), test::cup("cup-2", 0.2, 0)});
  for (const TripCandidate& c : tripCandidates(scene, model(), cost, widest())) {
    for (std::size_t a = 0; a < c.actions.size(); ++a)
      EXPECT_DOUBLE_EQ(c.estimates[a].expected_seconds, cost.leastSeconds(kindOf(c.actions[a])));
  }
}

// A cost that claims a bound above what it estimates would let the builder leave out trips a
// plan needs: the builder refuses it at the first estimate below the bound.
class OverclaimingCost final : public ActionCost {
 public:
  std::string_view name() const override { return "overclaiming"; }
  Result<ActionEstimate> estimate(const Action& action, const TableState& before) const override {
    return test::simpleCost(false).estimate(action, before);
  }
  double leastSeconds(ActionKind /*kind*/) const override { return 1000.0; }
};

TEST(CostBounds, ACostBelowItsOwnBoundIsRefusedNamingTheAction) {
  const OverclaimingCost cost;
  const TableState scene = test::loose({test::cup("cup-1", 0.1, 0.0)});
  try {
    (void)tripCandidates(scene, model(), cost, CandidateOptions{});
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the \"overclaiming\" cost estimated"), std::string::npos) << what;
    EXPECT_NE(what.find("cup-1"), std::string::npos) << what;
    EXPECT_NE(what.find("below its own least 1000"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace busboy
