#include "detect/detect_options.h"

#include "cli/command_line.h"

namespace busboy {

std::string detectHelpText() {
  return "Usage: busboy-detect FRAME_DIR [--json FILE] [--annotate FILE]\n"
         "\n"
         "Detects cups, bowls, utensils and stacks of them in a frame folder (color.png, depth.png,\n"
         "camera.json) and prints the table state in the scene file format: x, y the centre of each\n"
         "item's footprint and theta a utensil's axis, in the table frame. What it cannot explain\n"
         "goes to standard error.\n"
         "  --json FILE      write the scene file to FILE instead of standard output\n"
         "  --annotate FILE  write the colour image with the detections drawn (PNG): rims, utensil\n"
         "                   boxes and axes, grasp points, ids with confidence, what is unexplained\n"
         "  -h, --help       this help\n"
         "Exit status: 0, 1 when the frame cannot be read, 2 for bad options.\n";
}

DetectParse parseDetectOptions(const std::vector<std::string>& args) {
  DetectParse result;
  DetectOptions& o = result.options;
  cli::CommandLine line(o.help);
  line.positional("frame", o.frame);
  line.option("--json", o.json);
  line.option("--annotate", o.annotate);
  result.error = line.parse(args);
  if (result.error.empty() && !o.help && o.frame.empty()) result.error = cli::required("a frame folder");
  return result;
}

}  // namespace busboy
