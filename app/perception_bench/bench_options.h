// Command-line options of busboy-perception-bench, parsed without side effects so they can be
// tested.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/tiers.h"

namespace busboy {

struct BenchOptions {
  std::vector<Tier> tiers{allTiers().begin(), allTiers().end()};
  int scenes = 60;                   // per tier
  std::uint64_t seed = 1;            // the scenes', as busboy-eval's
  bool noise = true;                 // the camera's
  bool artifacts = true;             // the D455's active-stereo artefacts
  std::vector<std::string> without;  // artefacts switched off one by one (twin/d455_artifacts.h)
  bool varied_utensils = true;  // utensils of several shapes and lengths (twin/utensil_shapes.h)
  std::optional<std::string> cell_file;  // --cell: the cell file (docs/cell-file.md)
  std::optional<std::string> failures;   // folder for the frames of scenes with a mistake
  std::optional<std::string> json;
  bool progress = true;
  bool help = false;
  bool version = false;  // --version
};

struct BenchParse {
  BenchOptions options;
  std::string error;  // empty when the arguments are valid
};

BenchParse parseBenchOptions(const std::vector<std::string>& args);
std::string benchHelpText();

}  // namespace busboy
