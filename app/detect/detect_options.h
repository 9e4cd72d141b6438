// Command-line options of busboy-detect, parsed without side effects so they can be tested.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace busboy {

struct DetectOptions {
  std::string frame;                     // the frame folder to detect in
  std::optional<std::string> json;       // write the scene file here instead of standard output
  std::optional<std::string> annotate;   // write the annotated colour image here
  std::optional<std::string> cell_file;  // --cell: the cell file; default the design's cell
  bool help = false;
  bool version = false;  // --version
};

struct DetectParse {
  DetectOptions options;
  std::string error;  // empty when the arguments are valid
};

DetectParse parseDetectOptions(const std::vector<std::string>& args);
std::string detectHelpText();

}  // namespace busboy
