#include "detect/detect_options.h"

#include "cli/cell_option.h"
#include "cli/command_line.h"

namespace busboy {

std::string detectHelpText() {
  return std::string(
             "Usage: busboy-detect FRAME_DIR [--json FILE] [--annotate FILE] [--cell FILE]\n"
             "\n"
             "Detects cups, bowls, utensils and stacks of them in a frame folder (color.png, depth.png,\n"
             "camera.json) and prints the table state in the scene file format: x, y the centre of each\n"
             "item's footprint and theta a utensil's axis, in the table frame. What it cannot explain\n"
             "goes to standard error.\n"
             "  --json FILE      write the scene file to FILE instead of standard output\n"
             "  --annotate FILE  write the colour image with the detections drawn (PNG): rims, utensil\n"
             "                   boxes and axes, grasp points, ids with confidence, what is unexplained\n") +
         cli::cellHelp() +
         "                     busboy-detect takes the table, the bin and the tableware sizes from it;\n"
         "                     the camera is the frame's own (its camera.json)\n"
         "  -h, --help       this help\n"
         "  --version        the version, the git revision and the resources' folder\n"
         "Exit status: 0, 1 when the frame or the cell file cannot be read, 2 for bad options.\n";
}

DetectParse parseDetectOptions(const std::vector<std::string>& args) {
  DetectParse result;
  DetectOptions& o = result.options;
  cli::CommandLine line(o.help, o.version);
  line.positional("frame", o.frame);
  line.option("--json", o.json);
  line.option("--annotate", o.annotate);
  line.option("--cell", o.cell_file);
  result.error = line.parse(args);
  if (result.error.empty() && !o.help && !o.version && o.frame.empty())
    result.error = cli::required("a frame folder");
  return result;
}

}  // namespace busboy
