// The outcome simulator: nominal with noise off, seeded noise, and each failure mode.
#include "sim/outcome_simulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "../planning/scene_builders.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"

namespace busboy {
namespace {

using test::bowl;
using test::cup;
using test::fork;
using test::model;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

using Ids = std::vector<std::string>;

class SimulatorTest : public ::testing::Test {
 protected:
  // cup-a is pulled to cup-b; fork-1 goes into bowl-1; cup-c and cup-d stand side by side.
  TableState scene = test::loose({cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0),
                                  bowl("bowl-1", 0.0, 0.18), fork("fork-1", 0.2, -0.2, 0.0),
                                  cup("cup-c", -0.2, -0.2), cup("cup-d", -0.1, -0.2)});
  ItemLocation at(const TableState& s, const std::string& id) const { return *s.locate(id); }

  Grasp single() const { return makeSingleGrasp(scene, at(scene, "cup-a"), 0.4, model()); }
  Grasp multi() const {
    return makeMultiGrasp(scene, at(scene, "cup-c"), at(scene, "cup-d"), model());
  }
  Pull pull() const {
    return *planPull(scene, at(scene, "cup-a").stack, at(scene, "cup-b").stack, model()).value;
  }
  StackMove stack() const {
    return *planStack(scene, at(scene, "fork-1"), at(scene, "bowl-1").stack, 0.0, model()).value;
  }
  PullGrasp pullGrasp() const {
    const TableState after = applyNominal(scene, Action{pull()});
    return PullGrasp{pull(),
                     makeMultiGrasp(after, at(after, "cup-a"), at(after, "cup-b"), model())};
  }
  StackGrasp stackGrasp() const {
    const TableState after = applyNominal(scene, Action{stack()});
    return StackGrasp{stack(), makeSingleGrasp(after, at(after, "bowl-1"), 1.0, model())};
  }
  std::vector<Action> all() const {
    return {Action{single()}, Action{multi()},     Action{pull()},
            Action{stack()},  Action{pullGrasp()}, Action{stackGrasp()}};
  }
};

TEST_F(SimulatorTest, NoiseOffGivesTheNominalOutcomeForEveryKind) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  for (const Action& a : all()) {
    ASSERT_TRUE(isAllowed(a, scene, model())) << describe(a);
    Rng rng(11);
    const StepOutcome out = sim.apply(scene, a, rng);
    EXPECT_EQ(out.state, applyNominal(scene, a)) << describe(a);
    EXPECT_THAT(out.dropped, IsEmpty()) << describe(a);
    EXPECT_THAT(out.left_behind, IsEmpty()) << describe(a);
    EXPECT_THAT(out.events, IsEmpty()) << describe(a);
  }
}

// The same stacks as the nominal outcome whatever their order: where the test above fails only
// on a pull, the content is right and the simulator has reordered the stacks.
TEST_F(SimulatorTest, NoiseOffGivesTheNominalStacksForEveryKind) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  for (const Action& a : all()) {
    Rng rng(11);
    const TableState nominal = applyNominal(scene, a);
    EXPECT_TRUE(test::sameStacksAnyOrder(sim.apply(scene, a, rng).state, nominal)) << describe(a);
  }
}

TEST_F(SimulatorTest, ReportsWhatHappenedToEachItem) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  Rng rng(1);
  const StepOutcome g = sim.apply(scene, Action{single()}, rng);
  EXPECT_EQ(g.binned, Ids{"cup-a"});
  EXPECT_EQ(g.trips, 1);
  EXPECT_THAT(g.moved, IsEmpty());

  const StepOutcome m = sim.apply(scene, Action{multi()}, rng);
  EXPECT_THAT(m.binned, UnorderedElementsAre("cup-c", "cup-d"));
  EXPECT_EQ(m.trips, 1);

  const StepOutcome p = sim.apply(scene, Action{pull()}, rng);
  EXPECT_EQ(p.moved, Ids{"cup-a"});
  EXPECT_THAT(p.binned, IsEmpty());
  EXPECT_EQ(p.trips, 0);

  const StepOutcome s = sim.apply(scene, Action{stack()}, rng);
  EXPECT_EQ(s.moved, Ids{"fork-1"});
  EXPECT_EQ(s.trips, 0);

  const StepOutcome pg = sim.apply(scene, Action{pullGrasp()}, rng);
  EXPECT_THAT(pg.binned, UnorderedElementsAre("cup-a", "cup-b"));
  EXPECT_THAT(pg.moved, IsEmpty()) << "binned items have not merely moved";
  EXPECT_EQ(pg.trips, 1);

  const StepOutcome sg = sim.apply(scene, Action{stackGrasp()}, rng);
  EXPECT_THAT(sg.binned, UnorderedElementsAre("bowl-1", "fork-1"));
  EXPECT_THAT(sg.moved, IsEmpty());
  EXPECT_EQ(sg.trips, 1);
  EXPECT_EQ(sg.state.itemCount(), 4U);
}

TEST_F(SimulatorTest, NoiseIsDeterministicForAFixedSeed) {
  const OutcomeSimulator sim(model(), NoiseModel{});
  int pull_ends_differ = 0;
  Vec2 first_end{};
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const Action& a : all()) {
      Rng r1(seed);
      Rng r2(seed);
      const StepOutcome o1 = sim.apply(scene, a, r1);
      const StepOutcome o2 = sim.apply(scene, a, r2);
      EXPECT_EQ(o1.state, o2.state) << describe(a);
      EXPECT_EQ(o1.binned, o2.binned);
      EXPECT_EQ(o1.moved, o2.moved);
      EXPECT_EQ(o1.dropped, o2.dropped);
      EXPECT_EQ(o1.left_behind, o2.left_behind);
      EXPECT_EQ(o1.events, o2.events);
      EXPECT_EQ(o1.trips, o2.trips);
    }
    Rng rng(seed);
    const StepOutcome p = sim.apply(scene, Action{pull()}, rng);
    const Vec2 end = p.state.item(*p.state.locate("cup-a")).centre();
    if (seed == 1) first_end = end;
    pull_ends_differ += end == first_end ? 0 : 1;
  }
  EXPECT_GT(pull_ends_differ, 0) << "the noise never moved the pull's end";
}

TEST_F(SimulatorTest, CertainGraspFailureLeavesItemsOrDropsThem) {
  NoiseModel slip = NoiseModel::off();
  slip.grasp_failure_base = 1.0;
  const OutcomeSimulator slipping(model(), slip);
  Rng rng(4);
  const StepOutcome left = slipping.apply(scene, Action{multi()}, rng);
  EXPECT_THAT(left.left_behind, UnorderedElementsAre("cup-c", "cup-d"));
  EXPECT_THAT(left.binned, IsEmpty());
  EXPECT_THAT(left.dropped, IsEmpty());
  EXPECT_EQ(left.state, scene);
  EXPECT_EQ(left.trips, 1);
  EXPECT_FALSE(left.events.empty());

  NoiseModel drop = slip;
  drop.drop_share = 1.0;
  const OutcomeSimulator dropping(model(), drop);
  const StepOutcome gone = dropping.apply(scene, Action{multi()}, rng);
  EXPECT_THAT(gone.dropped, UnorderedElementsAre("cup-c", "cup-d"));
  EXPECT_THAT(gone.binned, IsEmpty());
  EXPECT_THAT(gone.left_behind, IsEmpty());
  EXPECT_FALSE(gone.state.locate("cup-c"));
  EXPECT_FALSE(gone.state.locate("cup-d"));
  EXPECT_EQ(gone.state.itemCount(), 4U);
}

TEST_F(SimulatorTest, AWildStackLandsBesideTheTargetOrDrops) {
  NoiseModel wild = NoiseModel::off();
  wild.stack_placement_sigma = 1.0;
  const OutcomeSimulator sim(model(), wild);
  const TableState s = test::loose({cup("cup-1", -0.15, 0.0), bowl("bowl-1", 0.15, 0.05)});
  const StackMove move = *planStack(s, {0, 0}, 1, 0.0, model()).value;
  int beside = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const StepOutcome out = sim.apply(s, Action{move}, rng);
    ASSERT_FALSE(out.events.empty()) << "seed " << seed;
    const auto c = out.state.locate("cup-1");
    const auto b = out.state.locate("bowl-1");
    ASSERT_TRUE(b);
    if (c) {
      EXPECT_NE(c->stack, b->stack) << "seed " << seed << ": landed inside without an event";
      EXPECT_THAT(out.events.front(), HasSubstr("beside"));
      EXPECT_EQ(out.moved, Ids{"cup-1"});
      EXPECT_FALSE(findOverlap(out.state, model().cell.tableware)) << "seed " << seed;
      for (const Footprint& f :
           stackFootprints(out.state.stack(c->stack), model().cell.tableware)) {
        EXPECT_GE(tableMargin(f, out.state.table()), 0.0);
      }
      ++beside;
    } else {
      EXPECT_EQ(out.dropped, Ids{"cup-1"});
    }
  }
  EXPECT_GT(beside, 0);
}

TEST_F(SimulatorTest, AnUnknownIdThrows) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  Rng rng(2);
  Pull p = pull();
  p.moved = "ghost";
  EXPECT_THROW((void)sim.apply(scene, Action{p}, rng), std::invalid_argument);
  StackMove s = stack();
  s.onto = "ghost";
  EXPECT_THROW((void)sim.apply(scene, Action{s}, rng), std::invalid_argument);
  s = stack();
  s.moved = "ghost";
  EXPECT_THROW((void)sim.apply(scene, Action{s}, rng), std::invalid_argument);
  PullGrasp pg = pullGrasp();
  pg.pull.moved = "ghost";
  EXPECT_THROW((void)sim.apply(scene, Action{pg}, rng), std::invalid_argument);
}

TEST_F(SimulatorTest, AGraspOfAnUnknownIdThrows) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  Rng rng(2);
  Grasp g = single();
  g.targets = {"ghost"};
  EXPECT_THROW((void)sim.apply(scene, Action{g}, rng), std::invalid_argument)
      << "outcome_simulator.h: throws std::invalid_argument when the action names an item not in truth";
}

TEST(Simulator, AFourCupStackGraspedFromTheBottomLiftsWhatTheJawsReach) {
  // Lips 0.09 .. 0.15: a spread of 0.06 from the bottom, 0.04 from the second cup.
  const TableState s = test::stacks(
      {{cup("c1", 0.0, 0.0), cup("c2", 0.0, 0.0), cup("c3", 0.0, 0.0), cup("c4", 0.0, 0.0)}});
  const Grasp g = makeSingleGrasp(s, {0, 0}, 0.0, model());
  EXPECT_FALSE(isAllowed(Action{g}, s, model()));
  const OutcomeSimulator sim(model(), NoiseModel::off());
  Rng rng(1);
  const StepOutcome out = sim.apply(s, Action{g}, rng);
  EXPECT_EQ(out.binned, (Ids{"c2", "c3", "c4"}));
  EXPECT_EQ(out.left_behind, Ids{"c1"});
  EXPECT_EQ(out.state, test::stacks({{cup("c1", 0.0, 0.0)}}));
  EXPECT_FALSE(out.events.empty());
}

TEST(Simulator, AMultiGraspOutOfReachTakesOnlyTheNearerUnit) {
  const TableState s = test::loose({cup("cup-a", -0.15, 0.0), cup("cup-b", 0.15, 0.0)});
  // Jaws centred near cup-a; cup-b is far beyond the opening.
  const Grasp g{{"cup-a", "cup-b"}, GraspPose{{-0.1, 0.0, 0.075}, 0.0}};
  const OutcomeSimulator sim(model(), NoiseModel::off());
  Rng rng(1);
  const StepOutcome out = sim.apply(s, Action{g}, rng);
  EXPECT_EQ(out.binned, Ids{"cup-a"});
  EXPECT_EQ(out.left_behind, Ids{"cup-b"});
  EXPECT_TRUE(out.state.locate("cup-b"));
}

}  // namespace
}  // namespace busboy
