#include "render/render_options.h"

#include <limits>

#include "cli/cell_option.h"
#include "cli/command_line.h"
#include "cli/lists.h"
#include "cli/numbers.h"

namespace busboy {

std::string renderHelpText() {
  return std::string(
             "Usage: busboy-render (--scene FILE | --tier T --seed S) --view camera|overview --out PATH\n"
             "\n"
             "Renders the simulated cell with no display (EGL, surfaceless Mesa).\n"
             "  --view camera      the D455's view: writes the frame folder PATH (color.png, depth.png,\n"
             "                     camera.json, scene.json)\n"
             "  --view overview    the whole cell from the side: writes the PNG file PATH\n"
             "\n"
             "Options:\n"
             "  --scene FILE       a scene file\n"
             "  --tier T           a generated scene of tier 0-cups, 0-bowls, 0-utensils, 1 or 2 (default 2)\n"
             "  --seed S           the generated scene's seed, and the camera noise's (default 1)\n"
             "  --joints LIST      six joint angles in radians, comma-separated (default: home above the bin)\n"
             "  --gripper W        finger opening in metres (default 0.085)\n"
             "  --noise on|off     camera noise (default on)\n"
             "  --arm ARM          ur5 (default) or ur5e; with --cell, the file's robot.arm\n") +
         cli::cellHelp() +
         "                     (--view camera shoots with the file's intrinsics and camera pose)\n"
         "  --urdf FILE        another cell description; --mesh-path DIR where its meshes resolve\n"
         "  --show-plan POLICY draw the next action of random, pull or stack: ghost grippers, pull\n"
         "                     arrows, drop markers, the items it takes highlighted (overview only)\n"
         "  --size WxH         overview image size (default 1280x720)\n"
         "  --bench N          render N frames of each view and print the median frame times\n"
         "  -h, --help         this help\n"
         "  --version          the version, the git revision and the resources' folder\n";
}

namespace {

// Six joint angles in radians, comma-separated; the message shows the whole list.
cli::Reading<JointVector> readJoints(const std::string& text) {
  const std::vector<std::string> parts = splitList(text);
  JointVector q{};
  bool valid = parts.size() == kArmJoints;
  for (std::size_t i = 0; valid && i < kArmJoints; ++i) valid = parseNumber(parts[i], q[i]);
  if (!valid)
    return cli::Reading<JointVector>::refused(cli::expected("six angles in radians", text));
  return cli::Reading<JointVector>::accepted(q);
}

struct ImageSize {
  int width = 0;
  int height = 0;
};

// WxH, each side from 16 to 8192 pixels.
cli::Reading<ImageSize> readSize(const std::string& text) {
  const auto x = text.find('x');
  ImageSize size;
  const bool valid = x != std::string::npos && parseNumber(text.substr(0, x), size.width) &&
                     parseNumber(text.substr(x + 1), size.height) && size.width >= 16 &&
                     size.height >= 16 && size.width <= 8192 && size.height <= 8192;
  if (!valid)
    return cli::Reading<ImageSize>::refused(cli::expected("WxH between 16 and 8192", text));
  return cli::Reading<ImageSize>::accepted(size);
}

}  // namespace

RenderParse parseRenderOptions(const std::vector<std::string>& args) {
  RenderParse result;
  RenderOptions& o = result.options;
  std::optional<ImageSize> size;
  cli::CommandLine line(o.help, o.version);
  line.option("--scene", o.scene_file);
  line.option("--cell", o.cell_file);
  line.option("--tier", o.tier, cli::tier());
  line.option("--seed", o.seed, cli::seed());
  line.option("--view", o.view, cli::oneOf({"camera", "overview"}));
  line.option("--out", o.out);
  line.option("--joints", o.joints, readJoints);
  line.option("--gripper", o.gripper_width,
              cli::number(0.0, 0.085, "an opening from 0 to 0.085 m"));
  line.option("--noise", o.noise, cli::onOff());
  line.option("--arm", o.arm, cli::oneOf({"ur5", "ur5e"}));
  line.option("--urdf", o.urdf_file);
  line.repeatable("--mesh-path", o.mesh_paths);
  line.option("--size", size, readSize);
  line.option("--show-plan", o.show_plan, cli::oneOf({"random", "pull", "stack"}));
  line.option("--bench", o.bench_frames,
              cli::wholeNumber(1, std::numeric_limits<int>::max(), "a number of frames"));
  result.error = line.parse(args);
  if (!result.error.empty() || o.help || o.version) return result;
  result.error = cli::armBesideCell(line.given("--arm"), line.given("--cell"));
  if (!result.error.empty()) return result;
  if (size) {
    o.width = size->width;
    o.height = size->height;
  }
  if (!o.out && o.bench_frames == 0) result.error = cli::required("--out");
  return result;
}

}  // namespace busboy
