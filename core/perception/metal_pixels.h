// Cutlery from the colour image. A D455 loses much of a steel fork's depth (shiny metal, thin
// tines) and sees nothing of one lying flat (3 mm is within the depth noise), but the colour
// camera sees every utensil: steel is dark grey on the white table, and the cups and bowls are
// coloured. As the paper's pipeline did, utensils are found from colour where depth fails:
//  - metal pixels: darker than the table and unsaturated;
//  - a metal pixel with no depth takes the height of the nearest metal pixel with a reading in
//    its row or column (the same utensil), or lies just above the table;
//  - every metal pixel marks its height-map cell, which then counts as an object however low.
#pragma once

#include <cstdint>
#include <vector>

#include "perception/height_map.h"
#include "perception/rgbd_frame.h"

namespace busboy {

struct MetalColourParameters {
  double max_luminance = 0.7;    // of the table's (its median luminance where depth sees the table)
  double min_luminance = 0.08;   // of the table's: darker is a dish's shadowed inside, not steel
  double max_saturation = 0.35;  // (max - min) / max of R, G and B
  int fill_reach = 12;           // px along a row or column to a metal pixel with a reading
  double fill_height = 0.003;    // m above the table of a metal pixel no reading is near
  double lift = 0.0045;  // m: a marked cell stands at least this high (above the object threshold)
  double edge_margin =
      0.005;  // m inside the table's edge: beyond, the colour is the floor's as much as metal's
};

inline constexpr std::uint8_t kMetalPixel = 1;
inline constexpr std::uint8_t kColouredPixel = 2;  // saturated and not bright: a dish

// Per pixel (width * height) kMetalPixel where the colour image shows metal over the table,
// kColouredPixel where it shows a dish's colour, 0 elsewhere; empty for a frame without colour.
// Pixels outside the table's image (the floor, the bin) are never metal.
std::vector<std::uint8_t> metalPixels(const RgbdFrame& frame, const TableSize& table,
                                      const MetalColourParameters& parameters = {});

// The frame's depth where metal pixels had none, as described above.
void fillMetalDepth(RgbdFrame& frame, const std::vector<std::uint8_t>& metal,
                    const MetalColourParameters& parameters = {});

// Marks the cells of the metal pixels in `map`, placed by the (filled) depth; a metal pixel
// beside a coloured one (a dish's rim blending into the table looks grey) is left out.
void markMetalCells(HeightMap& map, const RgbdFrame& frame, const TableSize& table,
                    const std::vector<std::uint8_t>& metal,
                    const MetalColourParameters& parameters = {});

}  // namespace busboy
