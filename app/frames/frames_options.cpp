#include "frames/frames_options.h"

#include "cli/command_line.h"

namespace busboy {

std::string framesHelpText() {
  return "Usage: busboy-frames import SOURCE --intrinsics FILE --out DIR [--depth-scale S] [--fps F]\n"
         "       busboy-frames info RECORDING\n"
         "\n"
         "import  turns frames exported by other software into a busboy recording (busboy --camera\n"
         "        recording:DIR plays it; busboy-detect reads any of its frames). SOURCE holds pairs of\n"
         "        a colour PNG and a 16-bit depth PNG aligned to colour, named as librealsense's\n"
         "        rs-convert and the RealSense Viewer write them (<name>_Color_<ms>.png,\n"
         "        <name>_Depth_<ms>.png), paired in the order of their names.\n"
         "  --intrinsics FILE  the colour stream's intrinsics as JSON in librealsense's names:\n"
         "                     {\"width\": 1280, \"height\": 720, \"ppx\": 643.0, \"ppy\": 361.0,\n"
         "                      \"fx\": 645.7, \"fy\": 644.8}\n"
         "  --out DIR          the new recording (a new or empty folder)\n"
         "  --depth-scale S    metres per depth unit (default 0.001, the D455's)\n"
         "  --fps F            frames per second where a name has no time (default 30)\n"
         "  The camera is taken to stand where the cell's D455 does (0.83 m above the table's centre).\n"
         "info    lists a recording: its frames, their times, the camera's intrinsics.\n"
         "  -h, --help         this help\n"
         "  --version          the version, the git revision and the resources' folder\n";
}

FramesParse parseFramesOptions(const std::vector<std::string>& args) {
  FramesParse out;
  FramesOptions& o = out.options;
  if (args.empty()) {
    out.error = "a command is required: import or info (see --help)";
    return out;
  }
  if (args.front() == "-h" || args.front() == "--help") {
    o.help = true;
    return out;
  }
  if (args.front() == "--version") {
    o.version = true;
    return out;
  }
  o.command = args.front();
  if (o.command != "import" && o.command != "info") {
    out.error = "unknown command '" + o.command + "': import or info (see --help)";
    return out;
  }
  cli::CommandLine line(o.help, o.version);
  line.positional(o.command == "import" ? "SOURCE" : "RECORDING", o.source);
  if (o.command == "import") {
    line.option("--out", o.out);
    line.option("--intrinsics", o.intrinsics);
    line.option("--depth-scale", o.depth_scale, cli::number(1e-6, 1.0, "metres per unit"));
    line.option("--fps", o.fps, cli::number(0.1, 1000.0, "frames per second"));
  }
  out.error = line.parse(std::vector<std::string>(args.begin() + 1, args.end()));
  if (!out.error.empty() || o.help || o.version) return out;
  if (o.source.empty()) {
    out.error =
        cli::required(o.command == "import" ? "SOURCE, the exported frames' folder," : "RECORDING");
  } else if (o.command == "import" && !o.out) {
    out.error = cli::required("--out");
  } else if (o.command == "import" && !o.intrinsics) {
    out.error = cli::required("--intrinsics");
  }
  return out;
}

}  // namespace busboy
