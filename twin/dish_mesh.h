// The twin's cups and bowls, made from the tableware catalogue's dimensions rather than read from
// a file, so that every model a cell file lists is drawn as the planner and the detector see it.
#pragma once

#include <string>

#include "model/cell_parameters.h"

namespace busboy {

// A dish as the text of an OBJ mesh, in its own frame (metres, z up, the foot's centre at the
// origin): the outer wall from the foot (base_radius, z = 0) up to the lip (rim_radius, height),
// the lip `wall` thick, the inner wall down to the floor (floor_thickness up), turned about z in
// `segments` steps. The same profile resources/make_cell_description.py turned for the meshes of
// earlier versions.
std::string dishObj(const DishDimensions& dish, double floor_thickness, int segments = 48);

}  // namespace busboy
