// Fork or spoon from the camera's own pixels (about 1.3 mm apart on the table) rather than the
// 2 mm height map: at that resolution the gaps between a fork's tines show as points down on
// what it lies on, and the spoon's waist before its bowl as a narrow neck. The material width
// along the axis is compared with the two shapes' (perception/utensil_shape.h).
#pragma once

#include <functional>

#include <Eigen/Core>

#include "model/cell_parameters.h"
#include "perception/rgbd_frame.h"
#include "perception/utensil_shape.h"

namespace busboy {

struct UtensilPose {
  Eigen::Vector2d centre{0.0, 0.0};  // table frame, m
  double theta = 0.0;                // long axis, radians
  double support = 0.0;              // m above the table: where its ends rest
};

// `surface(p)`: the height (m above the table) of what the utensil lies on at table point p (the
// table, 0, or a dish's inside). Points where that surface stands above the utensil, or where
// something stands over it, say nothing and are left out.
VariantFit classifyFromPixels(const RgbdFrame& frame, const UtensilPose& pose, const UtensilDimensions& dims,
                              const std::function<double(const Eigen::Vector2d&)>& surface);

}  // namespace busboy
