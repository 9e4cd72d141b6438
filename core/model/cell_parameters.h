// The physical facts of the cell, in one place. Every dimension the planning core uses comes
// from here; the defaults are the paper's measurements and the design notes' chosen values.
// SI units: metres, radians. Positions are in the table frame (see vec.h).
//
// A CellParameters value is a fixed description: build it once, share it by const reference.
#pragma once

#include <string>
#include <vector>

#include "model/vec.h"

namespace busboy {

// A cup or a bowl: a truncated cone open at the top, seen from above as a circle.
struct DishDimensions {
  double rim_radius;   // outer radius at the lip (paper: cup 0.045, bowl 0.085)
  double base_radius;  // outer radius of the foot; smaller than the rim, so dishes taper
  double height;       // from the base to the lip
  double wall;         // wall thickness
  std::string name;    // the catalogue's name for this model, unique among the cell's dishes

  friend bool operator==(const DishDimensions&, const DishDimensions&) = default;
};

// How one dish model nests in another, where the cell says so rather than the shapes: the base of
// a dish `above` resting in a dish `below` stands `rise` metres above the base of `below`.
struct NestingRise {
  std::string above;  // a dish model's name
  std::string below;
  double rise = 0.0;

  friend bool operator==(const NestingRise&, const NestingRise&) = default;
};

// A fork or a spoon lying flat.
struct UtensilDimensions {
  double length = 0.17;          // paper: at most 0.17 x 0.018
  double width = 0.018;          // also the utensil's "radius" in the stacking rule (paper's r_u)
  double highest_point = 0.015;  // height of the highest point above what it lies on
  double thickness = 0.005;      // how much a utensil lying on another raises it
};

// A catalogue lists at most this many models of cup, and of bowl (table states carry their radii).
inline constexpr int kMaxDishModels = 8;

// The tableware catalogue: every model of cup and bowl the cell knows, and its utensils. An item
// names its model by an index into `cups` or `bowls` (Item::model); neither list is ever empty and
// the first of each is the model an item has unless it says otherwise.
struct TablewareDimensions {
  std::vector<DishDimensions> cups{{0.045, 0.032, 0.09, 0.003, "cup"}};
  std::vector<DishDimensions> bowls{{0.085, 0.050, 0.06, 0.003, "bowl"}};
  UtensilDimensions utensil{};
  // A dish nested in a dish of its own model sits this much higher than the one below (measured;
  // the paper's stacks).
  double same_kind_nesting_rise = 0.020;
  // A dish or a utensil resting on a dish's floor stands this far above the dish's base.
  double floor_thickness = 0.005;
  // Pairs of models whose nesting the cell gives; any other pair of different models nests as
  // their shapes allow (nestingRise in model/stack_geometry.h).
  std::vector<NestingRise> nesting;
};

struct GripperDimensions {
  double max_opening = 0.085;  // Robotiq 2F-85 stroke, the paper's w
  double jaw_height = 0.045;   // the paper's h: the vertical span the finger pads can clamp
  // Rim grasps close this far below the highest lip (the pads straddle the lip).
  double rim_grasp_depth = 0.015;
};

struct TableSize {
  double x = 0.78;  // extent along x; the table spans [-x/2, x/2]
  double y = 0.61;  // extent along y; the table spans [-y/2, y/2]

  friend bool operator==(const TableSize&, const TableSize&) = default;
};

struct BinGeometry {
  Vec2 centre{0.60, -0.20};
  double opening_x = 0.30;
  double opening_y = 0.30;
  double rim_z = 0.15;
};

struct CellParameters {
  TableSize table{};
  TablewareDimensions tableware{};
  GripperDimensions gripper{};
  BinGeometry bin{};
  double camera_height = 0.83;  // D455 above the table top, looking down
  // UR5 base in the table frame, on the table plane. 2 cm further back than the design notes'
  // (0, -0.40): there, the table edge within d4 = 0.109 m of the base axis cannot be reached
  // with the tool pointing down; from here every point of the table can.
  Vec2 robot_base{0.0, -0.42};
  double tcp_offset = 0.16;  // tool centre point below the flange
};

// The shared default cell of the paper's experiments.
const CellParameters& defaultCell();

}  // namespace busboy
