// Tests of the table state (model/table_state.h): its invariants (stable stacks, unique ids,
// non-empty stacks), the editing operations, and the overlap queries.
#include <gtest/gtest.h>

#include <vector>

#include "common/check.h"
#include "model/table_state.h"
#include "model_test_items.h"

namespace busboy {
namespace {

using test::dims;

using test::makeBowl;
using test::makeCup;
using test::makeStack;
using test::makeUtensil;

// Three stacks: [bowl-1, cup-1, fork-1] at the left, [cup-2] in the middle, [spoon-1] at right.
TableState sampleState() {
  return TableState(TableSize{},
                    {makeStack({makeBowl("bowl-1", -0.2, 0.0), makeCup("cup-1", -0.2, 0.0),
                                makeUtensil("fork-1", -0.2, 0.0, 0.3)}),
                     makeStack({makeCup("cup-2", 0.0, 0.1)}),
                     makeStack({makeUtensil("spoon-1", 0.2, -0.1, 1.0, UtensilVariant::Spoon)})});
}

std::vector<std::string> ids(const std::vector<Item>& items) {
  std::vector<std::string> out;
  out.reserve(items.size());
  for (const Item& it : items) out.push_back(it.id);
  return out;
}

TEST(FirstUnstableLevel, FindsTheFirstItemWiderThanItsSupport) {
  EXPECT_EQ(firstUnstableLevel(makeStack({makeCup("c")}), dims()), std::nullopt);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeBowl("b"), makeCup("c"), makeUtensil("f")}), dims()),
            std::nullopt);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeBowl("b1"), makeBowl("b2")}), dims()), std::nullopt);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeUtensil("f"), makeUtensil("s")}), dims()),
            std::nullopt);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeCup("c"), makeBowl("b")}), dims()), 1u);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeUtensil("f"), makeCup("c")}), dims()), 1u);
  EXPECT_EQ(firstUnstableLevel(makeStack({makeBowl("b"), makeCup("c"), makeBowl("b2")}), dims()),
            2u);
}

TEST(TableState, DefaultIsAnEmptyPaperTable) {
  const TableState state;
  EXPECT_TRUE(state.empty());
  EXPECT_EQ(state.itemCount(), 0u);
  EXPECT_DOUBLE_EQ(state.table().x, 0.78);
  EXPECT_DOUBLE_EQ(state.table().y, 0.61);
  EXPECT_EQ(state.locate("cup-1"), std::nullopt);
}

TEST(TableState, ConstructionChecksStability) {
  EXPECT_THROW(TableState(TableSize{}, {makeStack({makeCup("c"), makeBowl("b")})}), InternalError);
  EXPECT_THROW(TableState(TableSize{}, {makeStack({makeUtensil("f"), makeCup("c")})}),
               InternalError);
  EXPECT_THROW(TableState(TableSize{}, {makeStack({makeUtensil("f"), makeBowl("b")})}),
               InternalError);
  EXPECT_NO_THROW(TableState(
      TableSize{}, {makeStack({makeBowl("b"), makeCup("c"), makeUtensil("f"), makeUtensil("s")})}));
}

TEST(TableState, ConstructionChecksIdsAndItems) {
  EXPECT_THROW(
      TableState(TableSize{}, {makeStack({makeCup("x", -0.2)}), makeStack({makeBowl("x")})}),
      InternalError);
  EXPECT_THROW(TableState(TableSize{}, {makeStack({makeCup("x"), makeCup("x")})}), InternalError);
  EXPECT_THROW(TableState(TableSize{}, {makeStack({})}), InternalError);
  EXPECT_THROW(TableState(TableSize{}, {makeStack({makeCup("")})}), InternalError);
  Item no_variant = makeUtensil("u");
  no_variant.variant = UtensilVariant::None;
  EXPECT_THROW(TableState(TableSize{}, {makeStack({no_variant})}), InternalError);
  Item cup_with_variant = makeCup("c");
  cup_with_variant.variant = UtensilVariant::Spoon;
  EXPECT_THROW(TableState(TableSize{}, {makeStack({cup_with_variant})}), InternalError);
  EXPECT_THROW(TableState(TableSize{0.0, 0.61}), InternalError);
  EXPECT_THROW(TableState(TableSize{0.78, -1.0}), InternalError);
}

TEST(TableState, AccessorsAndLocate) {
  const TableState state = sampleState();
  EXPECT_FALSE(state.empty());
  EXPECT_EQ(state.stacks().size(), 3u);
  EXPECT_EQ(state.itemCount(), 5u);
  EXPECT_EQ(state.locate("bowl-1"), (ItemLocation{0, 0}));
  EXPECT_EQ(state.locate("fork-1"), (ItemLocation{0, 2}));
  EXPECT_EQ(state.locate("cup-2"), (ItemLocation{1, 0}));
  EXPECT_EQ(state.locate("spoon-1"), (ItemLocation{2, 0}));
  EXPECT_EQ(state.locate("plate-1"), std::nullopt);
  EXPECT_EQ(state.item({0, 1}).id, "cup-1");
  EXPECT_EQ(state.stack(0).top().id, "fork-1");
  EXPECT_EQ(state.stack(0).bottom().id, "bowl-1");
  EXPECT_EQ(ids(state.allItems()),
            (std::vector<std::string>{"bowl-1", "cup-1", "fork-1", "cup-2", "spoon-1"}));
  EXPECT_THROW((void)state.stack(3), InternalError);
  EXPECT_THROW((void)state.item({0, 3}), InternalError);
  EXPECT_THROW((void)state.item({5, 0}), InternalError);
}

TEST(TableState, TakeFromRemovesTheItemAndEverythingAbove) {
  TableState state = sampleState();
  const std::vector<Item> taken = state.takeFrom({0, 1});
  EXPECT_EQ(ids(taken), (std::vector<std::string>{"cup-1", "fork-1"}));
  EXPECT_EQ(state.itemCount(), 3u);
  ASSERT_EQ(state.stacks().size(), 3u);
  EXPECT_EQ(state.stack(0).size(), 1u);
  EXPECT_EQ(state.locate("cup-1"), std::nullopt);
  EXPECT_EQ(state.locate("fork-1"), std::nullopt);
  EXPECT_EQ(state.locate("bowl-1"), (ItemLocation{0, 0}));
}

TEST(TableState, TakeFromTheBottomDropsTheStackAndShiftsIndices) {
  TableState state = sampleState();
  const std::vector<Item> taken = state.takeFrom({0, 0});
  EXPECT_EQ(ids(taken), (std::vector<std::string>{"bowl-1", "cup-1", "fork-1"}));
  ASSERT_EQ(state.stacks().size(), 2u);
  EXPECT_EQ(state.locate("cup-2"), (ItemLocation{0, 0}));
  EXPECT_EQ(state.locate("spoon-1"), (ItemLocation{1, 0}));
  (void)state.takeFrom({1, 0});
  (void)state.takeFrom({0, 0});
  EXPECT_TRUE(state.empty());
}

TEST(TableState, TakeFromOutOfRangeThrowsAndChangesNothing) {
  TableState state = sampleState();
  const TableState before = state;
  EXPECT_THROW((void)state.takeFrom({0, 3}), InternalError);
  EXPECT_THROW((void)state.takeFrom({3, 0}), InternalError);
  EXPECT_EQ(state, before);
}

TEST(TableState, PlaceOnTopKeepsStability) {
  TableState state = sampleState();
  state.placeOnTop(1, {makeUtensil("fork-2", 0.0, 0.1, 0.0)});
  EXPECT_EQ(state.locate("fork-2"), (ItemLocation{1, 1}));
  state.placeOnTop(1, {makeUtensil("fork-3", 0.0, 0.1, 2.0), makeUtensil("fork-4", 0.0, 0.1)});
  EXPECT_EQ(state.stack(1).size(), 4u);
  EXPECT_EQ(state.stack(1).top().id, "fork-4");
  EXPECT_EQ(state.itemCount(), 8u);
}

TEST(TableState, UnstablePlacementThrowsAndChangesNothing) {
  TableState state = sampleState();
  const TableState before = state;
  EXPECT_THROW(state.placeOnTop(1, {makeBowl("bowl-2", 0.0, 0.1)}), InternalError);
  EXPECT_THROW(state.placeOnTop(0, {makeCup("cup-3", -0.2, 0.0)}), InternalError);  // on a fork
  EXPECT_THROW(state.placeOnTop(1, {makeCup("cup-3"), makeBowl("bowl-3")}), InternalError);
  EXPECT_THROW(state.placeOnTop(1, {}), InternalError);
  EXPECT_THROW(state.placeOnTop(7, {makeCup("cup-3")}), InternalError);
  EXPECT_EQ(state, before);
}

// The class promises to keep its invariants always; a rejected edit must not leave a
// duplicate id behind.
TEST(TableState, DuplicateIdPlacementThrowsAndChangesNothing) {
  TableState state = sampleState();
  const TableState before = state;
  EXPECT_THROW(state.placeOnTop(1, {makeUtensil("spoon-1", 0.0, 0.1, 0.0, UtensilVariant::Spoon)}),
               InternalError);
  EXPECT_EQ(state, before);
  EXPECT_EQ(state.stack(1).size(), 1u);
}

TEST(TableState, RestackMovesTheItemsOntoTheOtherStackAndDropsAStackLeftEmpty) {
  TableState state = sampleState();
  // The spoon (stack 2) onto the fork that tops bowl-1's stack.
  Stack merged = state.stack(0);
  merged.items.push_back(makeUtensil("spoon-1", -0.2, 0.0, 0.3, UtensilVariant::Spoon));
  state.restack({2, 0}, 0, merged);
  ASSERT_EQ(state.stacks().size(), 2u);
  EXPECT_EQ(state.stack(0), merged);
  EXPECT_EQ(state.locate("cup-2"), (ItemLocation{1, 0}));
  // Then the top part of that stack, the fork and the spoon, into cup-2: the stack keeps its
  // bowl and cup.
  Stack into_cup = state.stack(1);
  into_cup.items.push_back(makeUtensil("fork-1", 0.0, 0.1, 0.3));
  into_cup.items.push_back(makeUtensil("spoon-1", 0.0, 0.1, 0.3, UtensilVariant::Spoon));
  state.restack({0, 2}, 1, into_cup);
  EXPECT_EQ(state.stack(0).size(), 2u);
  EXPECT_EQ(state.stack(1), into_cup);
  // A cup onto a spoon is unstable: refused, and nothing changes.
  const TableState before = state;
  Stack unstable = state.stack(1);
  unstable.items.push_back(makeCup("cup-1", 0.0, 0.1));
  EXPECT_THROW(state.restack({0, 1}, 1, unstable), InternalError);
  EXPECT_EQ(state, before);
}

TEST(TableState, RestackRefusesAMergedStackOfOtherItemsNamingThem) {
  TableState state = sampleState();
  const TableState before = state;
  Stack wrong = state.stack(1);
  wrong.items.push_back(makeUtensil("fork-9", 0.0, 0.1, 0.0));
  try {
    state.restack({2, 0}, 1, wrong);
    FAIL() << "expected InternalError";
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("item 'fork-9' where 'spoon-1' belongs"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(state.restack({2, 0}, 1, state.stack(1)), InternalError);  // the spoon left out
  EXPECT_THROW(state.restack({1, 0}, 1, state.stack(1)), InternalError);  // onto its own stack
  EXPECT_EQ(state, before);
}

TEST(TableState, AddStackAppendsAndChecks) {
  TableState state = sampleState();
  EXPECT_EQ(state.addStack({makeBowl("bowl-2", 0.25, 0.15), makeBowl("bowl-3", 0.25, 0.15)}), 3u);
  EXPECT_EQ(state.locate("bowl-3"), (ItemLocation{3, 1}));
  const TableState before = state;
  EXPECT_THROW((void)state.addStack({makeCup("cup-9"), makeBowl("bowl-9")}), InternalError);
  EXPECT_THROW((void)state.addStack({}), InternalError);
  EXPECT_EQ(state, before);
}

TEST(TableState, AddStackWithADuplicateIdThrowsAndChangesNothing) {
  TableState state = sampleState();
  const TableState before = state;
  EXPECT_THROW((void)state.addStack({makeCup("cup-2", 0.3, 0.2)}), InternalError);
  EXPECT_EQ(state, before);
  EXPECT_EQ(state.stacks().size(), 3u);
}

TEST(TableState, MoveStackTranslatesEveryItem) {
  TableState state = sampleState();
  state.moveStack(0, {0.05, -0.02});
  for (const Item& it : state.stack(0).items) {
    EXPECT_NEAR(it.x, -0.15, 1e-12) << it.id;
    EXPECT_NEAR(it.y, -0.02, 1e-12) << it.id;
  }
  EXPECT_DOUBLE_EQ(state.stack(0).top().theta, 0.3);
  EXPECT_EQ(state.stack(1).bottom().x, 0.0);  // others untouched
  EXPECT_EQ(state.stack(1).bottom().y, 0.1);
  EXPECT_THROW(state.moveStack(3, {0.1, 0.0}), InternalError);
}

TEST(TableState, EqualityComparesTableAndStacks) {
  EXPECT_EQ(sampleState(), sampleState());
  TableState moved = sampleState();
  moved.moveStack(2, {0.001, 0.0});
  EXPECT_NE(moved, sampleState());
  const TableState other_table(TableSize{1.0, 1.0}, sampleState().stacks());
  EXPECT_NE(other_table, sampleState());
}

TEST(FindOverlap, ReportsItemsOfDifferentStacks) {
  EXPECT_EQ(findOverlap(sampleState(), dims()), std::nullopt);
  TableState state = sampleState();
  state.moveStack(1, {-0.1, -0.05});  // cup-2 to (-0.1, 0.05): into the bowl at (-0.2, 0)
  const auto overlap = findOverlap(state, dims());
  ASSERT_TRUE(overlap.has_value());
  EXPECT_EQ(overlap->first.stack, 0u);
  EXPECT_EQ(overlap->second, (ItemLocation{1, 0}));
  EXPECT_EQ(state.item(overlap->second).id, "cup-2");
}

TEST(FindOverlap, IgnoresItemsOfTheSameStackAndTouchingItems) {
  const TableState nested(
      TableSize{},
      {makeStack({makeBowl("b"), makeCup("c", 0.05, 0.0), makeUtensil("f", 0.05, 0.0, 1.2)})});
  EXPECT_EQ(findOverlap(nested, dims()), std::nullopt);
  const TableState touching(
      TableSize{}, {makeStack({makeCup("c1", 0.0, 0.0)}), makeStack({makeCup("c2", 0.09, 0.0)}),
                    makeStack({makeBowl("b", -0.13, 0.0)})});
  EXPECT_EQ(findOverlap(touching, dims()), std::nullopt);
}

TEST(FindOverlap, SeesAnUpperItemStickingOutOfItsStack) {
  // A fork lying in a cup reaches 0.085 along x; a cup 0.12 away is clear of the cup, not the fork.
  const TableState state(TableSize{},
                         {makeStack({makeCup("c1", 0.0, 0.0), makeUtensil("f", 0.0, 0.0, 0.0)}),
                          makeStack({makeCup("c2", 0.12, 0.0)})});
  const auto overlap = findOverlap(state, dims());
  ASSERT_TRUE(overlap.has_value());
  EXPECT_EQ(overlap->first, (ItemLocation{0, 1}));
  EXPECT_EQ(overlap->second, (ItemLocation{1, 0}));
}

TEST(StackGap, IsTheSmallestGapBetweenFootprints) {
  const Stack a = makeStack({makeCup("c1", 0.0, 0.0), makeUtensil("f", 0.0, 0.0, 0.0)});
  const Stack b = makeStack({makeCup("c2", 0.2, 0.0)});
  const auto prints_a = stackFootprints(a, dims());
  ASSERT_EQ(prints_a.size(), 2u);
  EXPECT_DOUBLE_EQ(prints_a[0].radius, 0.045);
  // Fork end at x = 0.085, cup rim at 0.2 - 0.045 = 0.155.
  EXPECT_NEAR(stackGap(prints_a, stackFootprints(b, dims())), 0.07, 1e-12);
}

}  // namespace
}  // namespace busboy
