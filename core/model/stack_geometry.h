// Heights in a stack, in metres above the table top (z of the table frame).
//
// Nesting follows the design notes: anything on a utensil rises by the utensil's thickness; a
// utensil in a dish rests on the floor (floor_thickness above the dish's base); a dish in a dish
// rises as the cell's nesting list says for the pair, or else by same_kind_nesting_rise in one of
// its own model and, in another model, as their shapes allow (shapeNestingRise): a cup in the
// design's bowl rests on the floor.
// The "lip" of a dish is its rim's top; for a utensil it is its highest point.
#pragma once

#include <cstddef>
#include <vector>

#include "model/cell_parameters.h"
#include "model/table_state.h"

namespace busboy {

// The least height (m) above the base of dish `below` at which dish `above` rests inside it:
// its foot on the floor (floor_thickness up) when it fits there, else where its wall meets the
// inner wall of `below` (both walls straight cones), or on the lip when it cannot go in.
double shapeNestingRise(const DishDimensions& above, const DishDimensions& below,
                        double floor_thickness);
// The height of the underside of `above`, resting directly on `below`, above the underside of
// `below`, by the rules above.
double nestingRise(const Item& below, const Item& above, const TablewareDimensions& dims);

// z of the underside of every item, bottom to top.
std::vector<double> baseHeights(const Stack& stack, const TablewareDimensions& dims);
// z of the lip of every item, bottom to top.
std::vector<double> lipHeights(const Stack& stack, const TablewareDimensions& dims);
// The highest point of the stack.
double stackTopHeight(const Stack& stack, const TablewareDimensions& dims);

// Spread of the lips that a rim grasp must clamp, over the items from `from_level` up: the
// dishes' lips (utensils lie inside them), or the utensils' tops when no dish is there.
double lipSpread(const Stack& stack, std::size_t from_level, const TablewareDimensions& dims);
// The lowest level k such that a grasp of [k, top] clamps every lip within the jaw height:
// 0 when the whole stack is graspable.
std::size_t lowestGraspableLevel(const Stack& stack, const TablewareDimensions& dims,
                                 const GripperDimensions& gripper);
// The z at which the fingers close for a grasp of [from_level, top]: the highest dish lip less
// rim_grasp_depth, or the top utensil's highest point when there is no dish. Never below 5 mm.
double graspHeight(const Stack& stack, std::size_t from_level, const TablewareDimensions& dims,
                   const GripperDimensions& gripper);
// The outer radius of a dish stack's footprint (its bottom rim); for a utensil at the bottom,
// half its width.
double stackOuterRadius(const Stack& stack, const TablewareDimensions& dims);

}  // namespace busboy
