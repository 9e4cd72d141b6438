// Command line of busboy-frames, parsed without side effects so it can be tested.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace busboy {

struct FramesOptions {
  std::string command;             // "import" or "info"
  std::string source;              // import: the exported frames' folder; info: the recording
  std::optional<std::string> out;  // import: the new recording's folder
  std::optional<std::string> intrinsics;
  double depth_scale = 0.001;  // m per depth unit
  double fps = 30.0;
  bool help = false;
  bool version = false;  // --version
};

struct FramesParse {
  FramesOptions options;
  std::string error;
};

FramesParse parseFramesOptions(const std::vector<std::string>& args);
std::string framesHelpText();

}  // namespace busboy
