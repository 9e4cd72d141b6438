#include "render/render_options.h"

#include "cli/numbers.h"

namespace busboy {

std::string renderHelpText() {
  return "Usage: busboy-render (--scene FILE | --tier T --seed S) --view camera|overview --out PATH\n"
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
         "  --arm ARM          ur5 (default) or ur5e\n"
         "  --urdf FILE        another cell description; --mesh-path DIR where its meshes resolve\n"
         "  --show-plan POLICY draw the next action of random, pull or stack: ghost grippers, pull\n"
         "                     arrows, drop markers, the items it takes highlighted (overview only)\n"
         "  --size WxH         overview image size (default 1280x720)\n"
         "  --bench N          render N frames of each view and print the median frame times\n"
         "  -h, --help         this help\n";
}

RenderParse parseRenderOptions(const std::vector<std::string>& args) {
  RenderParse result;
  RenderOptions& o = result.options;
  const auto fail = [&](std::string message) {
    result.error = std::move(message);
    return result;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      o.help = true;
      continue;
    }
    if (i + 1 >= args.size()) return fail(arg.rfind("--", 0) == 0 ? arg + " needs a value (see --help)" : "unknown argument '" + arg + "' (see --help)");
    const std::string v = args[++i];
    if (arg == "--scene") {
      o.scene_file = v;
    } else if (arg == "--tier") {
      const auto tier = parseTier(v);
      if (!tier) return fail("--tier: unknown tier '" + v + "' (expected 0-cups, 0-bowls, 0-utensils, 1 or 2)");
      o.tier = *tier;
    } else if (arg == "--seed") {
      if (!parseNumber(v, o.seed)) return fail("--seed: expected a non-negative whole number, got '" + v + "'");
    } else if (arg == "--view") {
      if (v != "camera" && v != "overview") return fail("--view: expected camera or overview, got '" + v + "'");
      o.view = v;
    } else if (arg == "--out") {
      o.out = v;
    } else if (arg == "--joints") {
      JointVector q{};
      std::size_t n = 0;
      std::size_t start = 0;
      while (start <= v.size()) {
        const std::size_t comma = v.find(',', start);
        const std::string part = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (n >= kArmJoints || !parseNumber(part, q[n])) return fail("--joints: expected six angles in radians, got '" + v + "'");
        ++n;
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (n != kArmJoints) return fail("--joints: expected six angles in radians, got '" + v + "'");
      o.joints = q;
    } else if (arg == "--gripper") {
      if (!parseNumber(v, o.gripper_width) || o.gripper_width < 0.0 || o.gripper_width > 0.085) {
        return fail("--gripper: expected an opening from 0 to 0.085 m, got '" + v + "'");
      }
    } else if (arg == "--noise") {
      if (v != "on" && v != "off") return fail("--noise: expected on or off, got '" + v + "'");
      o.noise = v == "on";
    } else if (arg == "--arm") {
      if (v != "ur5" && v != "ur5e") return fail("--arm: expected ur5 or ur5e, got '" + v + "'");
      o.arm = v;
    } else if (arg == "--urdf") {
      o.urdf_file = v;
    } else if (arg == "--mesh-path") {
      o.mesh_paths.push_back(v);
    } else if (arg == "--size") {
      const auto x = v.find('x');
      if (x == std::string::npos || !parseNumber(v.substr(0, x), o.width) || !parseNumber(v.substr(x + 1), o.height) ||
          o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
        return fail("--size: expected WxH between 16 and 8192, got '" + v + "'");
      }
    } else if (arg == "--show-plan") {
      if (v != "random" && v != "pull" && v != "stack") return fail("--show-plan: expected random, pull or stack, got '" + v + "'");
      o.show_plan = v;
    } else if (arg == "--bench") {
      if (!parseNumber(v, o.bench_frames) || o.bench_frames < 1) return fail("--bench: expected a number of frames, got '" + v + "'");
    } else {
      return fail("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (!o.help && !o.out && o.bench_frames == 0) return fail("--out is required (see --help)");
  return result;
}

}  // namespace busboy
