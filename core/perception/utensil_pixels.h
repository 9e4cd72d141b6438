// Fork or spoon from the camera's own pixels (about 1.3 mm apart on the table) rather than the
// 2 mm height map: at that resolution the gaps between a fork's tines show, and the spoon's
// waist before its bowl as a narrow neck. Material is what the colour image shows as metal
// (perception/metal_pixels.h), which a D455 keeps where its depth of shiny, thin tines is gone;
// a frame without colour falls back on depth (points above what the utensil lies on). The
// material width along the axis, scaled to the shapes' 0.17 m, is compared with the two shapes'
// (perception/utensil_shape.h), so a 0.15 m fork and a 0.21 m one are told apart alike.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "model/cell_parameters.h"
#include "perception/rgbd_frame.h"
#include "perception/utensil_shape.h"

namespace busboy {

struct UtensilPose {
  Eigen::Vector2d centre{0.0, 0.0};  // table frame, m
  double theta = 0.0;                // long axis, radians
  double support = 0.0;              // m above the table: where its ends rest
  double length = 0.0;               // m, as seen; 0 or implausible: the cell's utensil length
};

// `surface(p)`: the height (m above the table) of what the utensil lies on at table point p (the
// table, 0, or a dish's inside). Points where that surface stands above the utensil, or where
// something stands over it, say nothing and are left out.
// `metal`: metalPixels(frame), or empty to use depth alone.
VariantFit classifyFromPixels(const RgbdFrame& frame, const std::vector<std::uint8_t>& metal,
                              const UtensilPose& pose, const UtensilDimensions& dims,
                              const std::function<double(const Eigen::Vector2d&)>& surface);

}  // namespace busboy
