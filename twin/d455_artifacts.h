// What an active-stereo D455 does to depth that an ideal renderer does not, each effect a named,
// documented parameter, seeded and switchable one by one.
//
// The D455 measures depth in its left imager's frame by matching the left image against the
// right one (95 mm to the right, along the left imager's +x), then the SDK's align maps that
// depth into the colour camera, which sits beside the left imager. So:
//  - depth is rendered from the left imager (colour pose shifted by -colour_offset_x along x),
//    the artefacts of matching are applied there, then the depth is mapped pixel by pixel into
//    the colour image as rs2::align does (each depth pixel's extent splatted, the nearest kept);
//  - where the right imager cannot see what the left one sees there is no reading: a band on the
//    left (-u) side of every tall edge, as wide as the disparity jump across it;
//  - depth noise and quantisation act on disparity d = fx * baseline / Z, so they grow as Z^2;
//  - shiny metal (the utensils), dark and very steep surfaces lose readings in blobs; parts of
//    the metal narrower than the matching window (a fork's tines) give none at all;
//  - pixels along depth edges blend the two depths (flying pixels).
// Frames: the colour camera's optical frame (x right, y down, z forward) is the frame's
// camera_to_table; the depth (left) imager has the same orientation.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "model/camera_frame.h"

namespace busboy {

struct D455Artifacts {
  bool enabled = false;
  // Geometry of the stereo pair and of the colour camera (m, in the left imager's frame).
  double baseline = 0.095;          // left to right imager, along +x
  double colour_offset_x = -0.059;  // the colour camera's position along x (about; per unit)
  // Disparity: the D4 ASIC's subpixel step (px); noise RMS comes from CameraNoise.
  double subpixel_step = 1.0 / 32.0;
  bool occlusion = true;        // no reading where the right imager is blocked
  bool align_to_colour = true;  // depth mapped into the colour camera (leaves its own holes)
  // Flying pixels: a pixel whose 4-neighbour lies this much farther or nearer is on an edge, and
  // with this probability reads a blend of the two depths (uniform in between).
  double edge_jump = 0.01;  // m
  double flying_rate = 0.5;
  // Dropouts, each a share of the surface's pixels, in square blobs of blob_size pixels.
  double metal_dropout = 0.35;  // shiny metal: the utensils
  double dark_dropout = 0.05;   // dark surfaces (luminance below dark_level, 0..1)
  double dark_level = 0.3;
  double steep_start = 1.22;  // rad between surface normal and view ray: dropouts begin (70 deg)
  double steep_full = 1.48;   // rad: no reading at all (85 deg)
  int blob_size = 4;          // px
  // Metal narrower than this (px, in any direction) gives no reading: a fork's tines.
  int thin_width = 3;
};

// The artefacts by name, for switching one off: occlusion, align, quantisation, flying, metal,
// dark, steep, thin.
std::span<const std::string_view> d455ArtifactNames();
// Turns the named artefact off; throws std::invalid_argument naming an unknown one.
void switchOff(D455Artifacts& artifacts, std::string_view name);

// The artefacts applied to one rendered view. All images are width * height, row 0 at the top.
struct StereoViews {
  CameraIntrinsics intrinsics;      // of both the depth and the colour images
  std::vector<float> depth_z;       // m along the left imager's z, 0 where nothing
  std::vector<std::uint8_t> metal;  // 1 where the left imager sees metal
  const std::vector<std::uint8_t>* colour = nullptr;  // RGB of the colour camera
};

// Depth as the D455 gives it aligned to colour, in millimetres (0 = no reading).
// disparity_sigma: the subpixel disparity noise RMS (px), 0 for none; seed: the frame's draw.
std::vector<std::uint16_t> applyD455Artifacts(const D455Artifacts& artifacts, StereoViews views,
                                              double disparity_sigma, std::uint64_t seed);

}  // namespace busboy
