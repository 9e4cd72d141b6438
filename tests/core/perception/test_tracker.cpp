// Item identities kept across perceived tables.
#include "perception/tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planning/nominal_outcome.h"
#include "planning/policy.h"

namespace busboy {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

Item cup(const std::string& id, double x, double y) {
  return Item{id, Kind::Cup, UtensilVariant::None, x, y, 0.0};
}
Item bowl(const std::string& id, double x, double y) {
  return Item{id, Kind::Bowl, UtensilVariant::None, x, y, 0.0};
}
Item fork(const std::string& id, double x, double y) {
  return Item{id, Kind::Utensil, UtensilVariant::Fork, x, y, 0.5};
}
Item spoon(const std::string& id, double x, double y) {
  return Item{id, Kind::Utensil, UtensilVariant::Spoon, x, y, 0.5};
}

TableState table(std::vector<std::vector<Item>> stacks) {
  std::vector<Stack> out;
  for (auto& s : stacks) out.push_back(Stack{std::move(s)});
  return TableState(TableSize{}, std::move(out));
}

TEST(Tracker, KeepsIdsOfItemsSeenAgainNearWhereTheyWere) {
  const TableState expected =
      table({{cup("cup-1", 0.0, 0.0)}, {bowl("bowl-1", 0.2, 0.1)}, {fork("fork-2", -0.2, 0.1)}});
  // Seen again with a few millimetres of error, in another order and with provisional ids.
  const TableState detected =
      table({{fork("d0", -0.203, 0.101)}, {cup("d1", 0.004, -0.002)}, {bowl("d2", 0.2, 0.1)}});
  const TrackResult r = trackItems(expected, detected);
  EXPECT_THAT(r.matched, UnorderedElementsAre("cup-1", "bowl-1", "fork-2"));
  EXPECT_THAT(r.appeared, IsEmpty());
  EXPECT_THAT(r.vanished, IsEmpty());
  EXPECT_THAT(r.moved, IsEmpty());
  ASSERT_TRUE(r.state.locate("fork-2").has_value());
  EXPECT_NEAR(r.state.item(*r.state.locate("fork-2")).x, -0.203,
              1e-12);  // the new position is kept
}

TEST(Tracker, NeverMatchesAcrossKindsOrVariantsOrBeyondTheGate) {
  const TableState expected = table({{cup("cup-1", 0.0, 0.0)}, {fork("fork-1", 0.2, 0.0)}});
  const TableState detected =
      table({{bowl("d0", 0.0, 0.0)}, {spoon("d1", 0.2, 0.0)}, {cup("d2", 0.0, 0.2)}});
  const TrackResult r = trackItems(expected, detected);
  EXPECT_THAT(r.matched, IsEmpty());
  EXPECT_THAT(r.vanished, UnorderedElementsAre("cup-1", "fork-1"));
  // Fresh ids continue each kind's numbering.
  EXPECT_THAT(r.appeared, UnorderedElementsAre("bowl-1", "spoon-1", "cup-2"));
}

TEST(Tracker, FollowsAPullAndAStackThroughTheExpectedState) {
  const PlanningModel& model = defaultPlanningModel();
  const TableState before =
      table({{cup("cup-1", -0.15, 0.0)}, {cup("cup-2", 0.15, 0.0)}, {bowl("bowl-1", 0.0, 0.2)}});
  Rng rng(1);
  const Decision pull = makePolicy("pull", model)->decide(before, rng);
  ASSERT_TRUE(std::holds_alternative<PullGrasp>(pull.action));
  const Pull& p = std::get<PullGrasp>(pull.action).pull;
  // The pull alone happened (the grasp failed): the cup moved 0.2 m, far beyond the gate.
  const TableState expected = applyNominal(before, Action{p});
  const Item moved = expected.item(*expected.locate(p.moved));
  TableState detected = table({{cup("a", moved.x + 0.003, moved.y)},
                               {cup("b", p.moved == "cup-1" ? 0.15 : -0.15, 0.0)},
                               {bowl("c", 0.0, 0.2)}});
  const TrackResult r = trackItems(expected, detected);
  EXPECT_THAT(r.vanished, IsEmpty());
  EXPECT_THAT(r.appeared, IsEmpty());
  EXPECT_TRUE(r.state.locate(p.moved).has_value());
  EXPECT_NEAR(r.state.item(*r.state.locate(p.moved)).x, moved.x + 0.003, 1e-12);
  // Against the state before the action, the same detections would lose the pulled cup.
  EXPECT_THAT(trackItems(before, detected).vanished, ElementsAre(p.moved));

  // A stack: the cup now lies in the bowl, and the detections show a stack of two.
  const TableState stacked_expected =
      table({{bowl("bowl-1", 0.0, 0.2), cup("cup-1", 0.0, 0.2)}, {cup("cup-2", 0.15, 0.0)}});
  const TableState stacked_seen =
      table({{bowl("x", 0.001, 0.2), cup("y", 0.002, 0.199)}, {cup("z", 0.15, 0.0)}});
  const TrackResult s = trackItems(stacked_expected, stacked_seen);
  const auto cup1 = s.state.locate("cup-1");
  ASSERT_TRUE(cup1.has_value());
  EXPECT_EQ(cup1->level, 1u);
  EXPECT_EQ(s.state.stack(cup1->stack).bottom().id, "bowl-1");
}

TEST(Tracker, ReportsItemsThatMovedWithinTheGate) {
  const TableState expected = table({{cup("cup-1", 0.0, 0.0)}});
  const TrackResult r = trackItems(expected, table({{cup("d", 0.03, 0.0)}}));
  EXPECT_THAT(r.matched, ElementsAre("cup-1"));
  EXPECT_THAT(r.moved, ElementsAre("cup-1"));
  EXPECT_THAT(trackItems(expected, table({{cup("d", 0.06, 0.0)}})).vanished, ElementsAre("cup-1"));
}

}  // namespace
}  // namespace busboy
