// Command-line options of busboy-eval, parsed without side effects so they can be tested.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/tiers.h"

namespace busboy {

struct EvalOptions {
  std::vector<Tier> tiers;                 // empty when a scene file is given
  std::optional<std::string> scene_file;
  std::vector<std::string> policies{"random", "pull", "stack"};
  int scenes = 100;
  std::uint64_t seed = 1;
  bool noise = true;
  int threads = 0;                         // 0: one per hardware thread
  std::optional<std::string> json_file;
  std::optional<std::string> csv_file;
  bool progress = true;
  bool help = false;
  bool version = false;
};

struct EvalParse {
  EvalOptions options;
  std::string error;  // empty when the arguments are valid
};

EvalParse parseEvalOptions(const std::vector<std::string>& args);
std::string evalHelpText();

}  // namespace busboy
