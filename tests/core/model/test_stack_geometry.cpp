// Tests of heights in a stack (model/stack_geometry.h) against the design notes: cup 0.09 tall,
// bowl 0.06, same-kind nesting rises 0.020, a cup in a bowl stands 0.005 up, a utensil's highest
// point is 0.015 and a utensil on a utensil rises 0.005; jaw height 0.045, rim grasp depth 0.015.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "common/check.h"
#include "model/stack_geometry.h"
#include "model_test_items.h"

namespace busboy {
namespace {

using test::dims;

using test::makeBowl;
using test::makeCup;
using test::makeStack;
using test::makeUtensil;
using testing::DoubleNear;
using testing::ElementsAre;

constexpr double kGeometryEps = 1e-12;
const GripperDimensions& gripper() { return defaultCell().gripper; }

TEST(StackGeometry, DefaultsMatchTheDesignNotes) {
  EXPECT_DOUBLE_EQ(dims().cups[0].height, 0.09);
  EXPECT_DOUBLE_EQ(dims().bowls[0].height, 0.06);
  EXPECT_DOUBLE_EQ(dims().cups[0].rim_radius, 0.045);
  EXPECT_DOUBLE_EQ(dims().bowls[0].rim_radius, 0.085);
  EXPECT_DOUBLE_EQ(dims().same_kind_nesting_rise, 0.020);
  EXPECT_DOUBLE_EQ(dims().floor_thickness, 0.005);
  EXPECT_DOUBLE_EQ(dims().utensil.highest_point, 0.015);
  EXPECT_DOUBLE_EQ(dims().utensil.thickness, 0.005);
  EXPECT_DOUBLE_EQ(gripper().jaw_height, 0.045);
  EXPECT_DOUBLE_EQ(gripper().rim_grasp_depth, 0.015);
  EXPECT_DOUBLE_EQ(gripper().max_opening, 0.085);
}

TEST(StackGeometry, SingleItems) {
  const Stack cup = makeStack({makeCup("c")});
  EXPECT_THAT(baseHeights(cup, dims()), ElementsAre(0.0));
  EXPECT_THAT(lipHeights(cup, dims()), ElementsAre(DoubleNear(0.09, kGeometryEps)));
  EXPECT_NEAR(stackTopHeight(cup, dims()), 0.09, kGeometryEps);
  EXPECT_NEAR(lipSpread(cup, 0, dims()), 0.0, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(cup, dims(), gripper()), 0u);
  EXPECT_NEAR(graspHeight(cup, 0, dims(), gripper()), 0.075, kGeometryEps);
  EXPECT_NEAR(stackOuterRadius(cup, dims()), 0.045, kGeometryEps);

  const Stack bowl = makeStack({makeBowl("b")});
  EXPECT_THAT(lipHeights(bowl, dims()), ElementsAre(DoubleNear(0.06, kGeometryEps)));
  EXPECT_NEAR(graspHeight(bowl, 0, dims(), gripper()), 0.045, kGeometryEps);
  EXPECT_NEAR(stackOuterRadius(bowl, dims()), 0.085, kGeometryEps);

  const Stack fork = makeStack({makeUtensil("f")});
  EXPECT_THAT(lipHeights(fork, dims()), ElementsAre(DoubleNear(0.015, kGeometryEps)));
  EXPECT_NEAR(graspHeight(fork, 0, dims(), gripper()), 0.015, kGeometryEps);
  EXPECT_NEAR(stackOuterRadius(fork, dims()), 0.009, kGeometryEps);
}

TEST(StackGeometry, ThreeNestedCups) {
  const Stack s = makeStack({makeCup("c1"), makeCup("c2"), makeCup("c3")});
  EXPECT_THAT(baseHeights(s, dims()),
              ElementsAre(DoubleNear(0.0, kGeometryEps), DoubleNear(0.02, kGeometryEps),
                          DoubleNear(0.04, kGeometryEps)));
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.09, kGeometryEps), DoubleNear(0.11, kGeometryEps),
                          DoubleNear(0.13, kGeometryEps)));
  EXPECT_NEAR(stackTopHeight(s, dims()), 0.13, kGeometryEps);
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.04, kGeometryEps);
  EXPECT_LE(lipSpread(s, 0, dims()), gripper().jaw_height);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 0u);
  EXPECT_NEAR(graspHeight(s, 0, dims(), gripper()), 0.13 - 0.015, kGeometryEps);
  EXPECT_NEAR(graspHeight(s, 2, dims(), gripper()), 0.13 - 0.015, kGeometryEps);
  EXPECT_NEAR(lipSpread(s, 1, dims()), 0.02, kGeometryEps);
  EXPECT_NEAR(lipSpread(s, 2, dims()), 0.0, kGeometryEps);
}

TEST(StackGeometry, FourNestedCupsAreGraspableOnlyFromTheSecond) {
  const Stack s = makeStack({makeCup("c1"), makeCup("c2"), makeCup("c3"), makeCup("c4")});
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.09, kGeometryEps), DoubleNear(0.11, kGeometryEps),
                          DoubleNear(0.13, kGeometryEps), DoubleNear(0.15, kGeometryEps)));
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.06, kGeometryEps);
  EXPECT_GT(lipSpread(s, 0, dims()), gripper().jaw_height);
  EXPECT_NEAR(lipSpread(s, 1, dims()), 0.04, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 1u);
  EXPECT_NEAR(graspHeight(s, 1, dims(), gripper()), 0.135, kGeometryEps);
}

TEST(StackGeometry, FiveNestedCupsAreGraspableFromTheThird) {
  const Stack s =
      makeStack({makeCup("c1"), makeCup("c2"), makeCup("c3"), makeCup("c4"), makeCup("c5")});
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.08, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 2u);
}

TEST(StackGeometry, CupInABowlStandsOnTheFloor) {
  const Stack s = makeStack({makeBowl("b"), makeCup("c")});
  EXPECT_THAT(baseHeights(s, dims()),
              ElementsAre(DoubleNear(0.0, kGeometryEps), DoubleNear(0.005, kGeometryEps)));
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.06, kGeometryEps), DoubleNear(0.095, kGeometryEps)));
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.035, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 0u);
  EXPECT_NEAR(graspHeight(s, 0, dims(), gripper()), 0.095 - 0.015, kGeometryEps);
  EXPECT_NEAR(stackTopHeight(s, dims()), 0.095, kGeometryEps);
  EXPECT_NEAR(stackOuterRadius(s, dims()), 0.085, kGeometryEps);
}

TEST(StackGeometry, TwoBowlsAndACupSpreadBeyondTheJaw) {
  const Stack s = makeStack({makeBowl("b1"), makeBowl("b2"), makeCup("c")});
  EXPECT_THAT(baseHeights(s, dims()),
              ElementsAre(DoubleNear(0.0, kGeometryEps), DoubleNear(0.02, kGeometryEps),
                          DoubleNear(0.025, kGeometryEps)));
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.06, kGeometryEps), DoubleNear(0.08, kGeometryEps),
                          DoubleNear(0.115, kGeometryEps)));
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.055, kGeometryEps);
  EXPECT_GT(lipSpread(s, 0, dims()), gripper().jaw_height);
  EXPECT_NEAR(lipSpread(s, 1, dims()), 0.035, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 1u);
  EXPECT_NEAR(graspHeight(s, 0, dims(), gripper()), 0.1, kGeometryEps);
}

TEST(StackGeometry, ThreeBowlsAreGraspable) {
  const Stack s = makeStack({makeBowl("b1"), makeBowl("b2"), makeBowl("b3")});
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.06, kGeometryEps), DoubleNear(0.08, kGeometryEps),
                          DoubleNear(0.10, kGeometryEps)));
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.04, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 0u);
}

TEST(StackGeometry, UtensilsInADishDoNotCountInTheLipSpread) {
  const Stack s = makeStack({makeBowl("b"), makeUtensil("f")});
  EXPECT_THAT(baseHeights(s, dims()),
              ElementsAre(DoubleNear(0.0, kGeometryEps), DoubleNear(0.005, kGeometryEps)));
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.06, kGeometryEps), DoubleNear(0.02, kGeometryEps)));
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.0, kGeometryEps);
  EXPECT_EQ(lowestGraspableLevel(s, dims(), gripper()), 0u);
  EXPECT_NEAR(graspHeight(s, 0, dims(), gripper()), 0.045, kGeometryEps);
  EXPECT_NEAR(stackTopHeight(s, dims()), 0.06, kGeometryEps);
  // Grasping only the utensil closes at its highest point.
  EXPECT_NEAR(lipSpread(s, 1, dims()), 0.0, kGeometryEps);
  EXPECT_NEAR(graspHeight(s, 1, dims(), gripper()), 0.02, kGeometryEps);

  const Stack deeper = makeStack({makeBowl("b"), makeCup("c"), makeUtensil("s")});
  EXPECT_THAT(lipHeights(deeper, dims()),
              ElementsAre(DoubleNear(0.06, kGeometryEps), DoubleNear(0.095, kGeometryEps),
                          DoubleNear(0.025, kGeometryEps)));
  EXPECT_NEAR(lipSpread(deeper, 0, dims()), 0.035, kGeometryEps);
  EXPECT_NEAR(graspHeight(deeper, 0, dims(), gripper()), 0.08, kGeometryEps);
  EXPECT_NEAR(graspHeight(deeper, 2, dims(), gripper()), 0.025, kGeometryEps);
}

TEST(StackGeometry, UtensilOnUtensilRisesByItsThickness) {
  const Stack s = makeStack({makeUtensil("f"), makeUtensil("s", 0.0, 0.0, 1.0)});
  EXPECT_THAT(baseHeights(s, dims()),
              ElementsAre(DoubleNear(0.0, kGeometryEps), DoubleNear(0.005, kGeometryEps)));
  EXPECT_THAT(lipHeights(s, dims()),
              ElementsAre(DoubleNear(0.015, kGeometryEps), DoubleNear(0.02, kGeometryEps)));
  // With no dish, the spread is over the utensils' tops.
  EXPECT_NEAR(lipSpread(s, 0, dims()), 0.005, kGeometryEps);
  EXPECT_NEAR(graspHeight(s, 0, dims(), gripper()), 0.02, kGeometryEps);
  EXPECT_NEAR(stackTopHeight(s, dims()), 0.02, kGeometryEps);
  EXPECT_NEAR(stackOuterRadius(s, dims()), 0.009, kGeometryEps);
}

TEST(StackGeometry, GraspHeightIsNeverBelowFiveMillimetres) {
  GripperDimensions deep = gripper();
  deep.rim_grasp_depth = 0.2;
  EXPECT_NEAR(graspHeight(makeStack({makeCup("c")}), 0, dims(), deep), 0.005, kGeometryEps);
  EXPECT_NEAR(graspHeight(makeStack({makeBowl("b"), makeUtensil("f")}), 0, dims(), deep), 0.005,
              kGeometryEps);
  TablewareDimensions flat = dims();
  flat.utensil.highest_point = 0.002;
  EXPECT_NEAR(graspHeight(makeStack({makeUtensil("f")}), 0, flat, gripper()), 0.005, kGeometryEps);
  EXPECT_NEAR(graspHeight(makeStack({makeUtensil("f"), makeUtensil("g")}), 0, flat, gripper()),
              0.007, kGeometryEps);
}

TEST(StackGeometry, JawHeightBoundaryIsInclusive) {
  const Stack s = makeStack({makeCup("c1"), makeCup("c2"), makeCup("c3")});
  GripperDimensions exact = gripper();
  exact.jaw_height = 0.04;
  EXPECT_EQ(lowestGraspableLevel(s, dims(), exact), 0u);
  GripperDimensions short_jaw = gripper();
  short_jaw.jaw_height = 0.039;
  EXPECT_EQ(lowestGraspableLevel(s, dims(), short_jaw), 1u);
  GripperDimensions tiny = gripper();
  tiny.jaw_height = 0.001;
  EXPECT_EQ(lowestGraspableLevel(s, dims(), tiny), 2u);
}

TEST(StackGeometry, CustomDimensionsAreUsed) {
  TablewareDimensions tall = dims();
  tall.cups[0].height = 0.12;
  tall.same_kind_nesting_rise = 0.03;
  const Stack s = makeStack({makeCup("c1"), makeCup("c2")});
  EXPECT_THAT(lipHeights(s, tall),
              ElementsAre(DoubleNear(0.12, kGeometryEps), DoubleNear(0.15, kGeometryEps)));
}

// The design's cup (rim 0.045, foot 0.032, 0.09 high, wall 0.003), an espresso cup and a plate.
const DishDimensions kCup{0.045, 0.032, 0.09, 0.003, "cup"};
const DishDimensions kEspresso{0.032, 0.022, 0.065, 0.0025, "espresso"};
const DishDimensions kPlate{0.10, 0.07, 0.03, 0.003, "plate"};

TEST(StackGeometry, DishesOfOtherModelsNestAsTheirShapesAllow) {
  // A foot that fits on the floor rests there: a cup in the design's bowl, an espresso in a cup.
  EXPECT_NEAR(shapeNestingRise(kCup, dims().bowls[0], 0.005), 0.005, kGeometryEps);
  EXPECT_NEAR(shapeNestingRise(kEspresso, kCup, 0.005), 0.005, kGeometryEps);
  // A foot wider than the floor stops where the inner wall is as wide as it: a cup in a cup
  // (inner wall 0.029 at 5 mm up, flaring 0.013 over 0.085) at 5 mm + 0.003 / (0.013 / 0.085).
  EXPECT_NEAR(shapeNestingRise(kCup, kCup, 0.005), 0.005 + 0.003 * 0.085 / 0.013, 1e-12);
  // Too wide to go in: on the lip.
  EXPECT_NEAR(shapeNestingRise(kPlate, kEspresso, 0.005), kEspresso.height, kGeometryEps);
  // Where the lip of the dish below is narrower than the wall of the one above where it passes.
  const DishDimensions wide_foot{0.05, 0.030, 0.03, 0.002, "tumbler"};
  const DishDimensions steep{0.04, 0.036, 0.02, 0.002, "ramekin"};
  const double z = shapeNestingRise(wide_foot, steep, 0.005);
  EXPECT_GT(z, 0.005);
  EXPECT_LE(wide_foot.base_radius + (wide_foot.rim_radius - wide_foot.base_radius) *
                                        (steep.height - z) / wide_foot.height,
            steep.rim_radius - steep.wall + 1e-12);
}

TEST(StackGeometry, TheCatalogueNamesHowPairsNest) {
  TablewareDimensions w = dims();
  w.cups.push_back(kEspresso);
  w.bowls.push_back(kPlate);
  Item espresso = makeCup("e");
  espresso.model = 1;
  Item plate = makeBowl("p");
  plate.model = 1;
  Item plate2 = plate;
  plate2.id = "p2";
  EXPECT_NEAR(nestingRise(makeCup("c"), espresso, w), 0.005, kGeometryEps);       // by shape
  EXPECT_NEAR(nestingRise(makeCup("c"), makeCup("c2"), w), 0.020, kGeometryEps);  // its own model
  EXPECT_NEAR(nestingRise(plate, plate2, w), 0.020, kGeometryEps);
  w.nesting = {NestingRise{"plate", "plate", 0.008}, NestingRise{"espresso", "cup", 0.03}};
  EXPECT_NEAR(nestingRise(plate, plate2, w), 0.008, kGeometryEps);  // the list comes first
  EXPECT_NEAR(nestingRise(makeCup("c"), espresso, w), 0.03, kGeometryEps);
  const Stack s = makeStack({plate, plate2, espresso});
  EXPECT_THAT(lipHeights(s, w),
              ElementsAre(DoubleNear(0.03, kGeometryEps), DoubleNear(0.038, kGeometryEps),
                          DoubleNear(0.008 + 0.005 + 0.065, kGeometryEps)));
  espresso.model = 2;
  EXPECT_THROW((void)lipHeights(makeStack({espresso}), w), InternalError);
}

TEST(StackGeometry, LevelsBeyondTheTopAreInternalErrors) {
  const Stack s = makeStack({makeBowl("b"), makeCup("c")});
  EXPECT_THROW((void)lipSpread(s, 2, dims()), InternalError);
  EXPECT_THROW((void)graspHeight(s, 2, dims(), gripper()), InternalError);
}

}  // namespace
}  // namespace busboy
