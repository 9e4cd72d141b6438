// The physical facts of the cell, in one place. Every dimension the planning core uses comes
// from here; the defaults are the paper's measurements and the design notes' chosen values.
// SI units: metres, radians. Positions are in the table frame (see vec.h).
//
// A CellParameters value is a fixed description: build it once, share it by const reference.
#pragma once

#include "model/vec.h"

namespace busboy {

// A cup or a bowl: a truncated cone open at the top, seen from above as a circle.
struct DishDimensions {
  double rim_radius;   // outer radius at the lip (paper: cup 0.045, bowl 0.085)
  double base_radius;  // outer radius of the foot; smaller than the rim, so dishes taper
  double height;       // from the base to the lip
  double wall;         // wall thickness
};

// A fork or a spoon lying flat.
struct UtensilDimensions {
  double length = 0.17;          // paper: at most 0.17 x 0.018
  double width = 0.018;          // also the utensil's "radius" in the stacking rule (paper's r_u)
  double highest_point = 0.015;  // height of the highest point above what it lies on
  double thickness = 0.005;      // how much a utensil lying on another raises it
};

struct TablewareDimensions {
  DishDimensions cup{0.045, 0.032, 0.09, 0.003};
  DishDimensions bowl{0.085, 0.050, 0.06, 0.003};
  UtensilDimensions utensil{};
  // A dish nested in a dish of the same kind sits this much higher than the one below.
  double same_kind_nesting_rise = 0.020;
  // A cup in a bowl, or a utensil in a dish, rests on the floor: this far above the dish's base.
  double floor_thickness = 0.005;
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
  double tcp_offset = 0.16;     // tool centre point below the flange
};

// The shared default cell of the paper's experiments.
const CellParameters& defaultCell();

}  // namespace busboy
