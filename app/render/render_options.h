// Command-line options of busboy-render, parsed without side effects so they can be tested.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/ur_parameters.h"
#include "scenario/tiers.h"

namespace busboy {

struct RenderOptions {
  std::optional<std::string> scene_file;
  std::optional<std::string> cell_file;  // --cell: the cell file; default the design's cell
  Tier tier = Tier::Two;
  std::uint64_t seed = 1;
  std::string view = "camera";  // or "overview"
  std::optional<std::string> out;
  std::optional<JointVector> joints;  // default: the cell's home pose
  double gripper_width = 0.085;
  bool noise = true;
  std::string arm = "ur5";
  std::optional<std::string> urdf_file;
  std::vector<std::string> mesh_paths;
  int width = 1280;  // overview image size
  int height = 720;
  std::optional<std::string> show_plan;  // a policy: draw its next action's overlays
  int bench_frames = 0;  // > 0: time this many frames of each view and print the medians
  bool help = false;
  bool version = false;  // --version
};

struct RenderParse {
  RenderOptions options;
  std::string error;
};

RenderParse parseRenderOptions(const std::vector<std::string>& args);
std::string renderHelpText();

}  // namespace busboy
