// busboy-render: renders the simulated cell headless, from the D455 (a frame folder) or from an
// overview viewpoint (a PNG).
#include <algorithm>
#include <chrono>
#include <iostream>

#include "cell_scene.h"
#include "cli/build_info.h"
#include "cli/cell_option.h"
#include "common/format.h"
#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "model/scene_file.h"
#include "offscreen_renderer.h"
#include "perception/rgbd_frame.h"
#include "planning/nominal_outcome.h"
#include "planning/policy.h"
#include "render/render_options.h"
#include "simulated_camera.h"

namespace {

using namespace busboy;

// A three-quarter view of the whole cell from the front right.
osg::Matrixd overviewView() {
  return osg::Matrixd::lookAt(osg::Vec3d(1.15, -1.55, 1.05), osg::Vec3d(0.12, -0.12, 0.05),
                              osg::Vec3d(0, 0, 1));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename F>
std::vector<double> timeFrames(int n, F&& render) {
  std::vector<double> ms;
  render();  // the first frame compiles the scene's GL objects
  for (int i = 0; i < n; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    render();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return ms;
}

int run(const RenderOptions& o) {
  const cli::ToolCell tool = cli::loadToolCell(o.cell_file, o.arm);
  const CellParameters& cell = tool.file.cell;
  UrdfRobot robot = loadCellRobot(
      tool.file.arm, o.urdf_file ? std::filesystem::path(*o.urdf_file) : std::filesystem::path(),
      {o.mesh_paths.begin(), o.mesh_paths.end()});
  cli::placeRobot(robot, tool);
  const CellMotion motion(robot.model, cell);
  TableState state = generateScene(o.tier, o.seed, cell);
  if (o.scene_file) {
    SceneDocument doc = loadScene(*o.scene_file, cell);
    for (const std::string& w : doc.warnings)
      std::cerr << "busboy-render: " << *o.scene_file << ": " << w << "\n";
    state = std::move(doc.state);
  }
  CellScene scene(std::move(robot), cell, resourceDirectory() / "meshes" / "tableware");
  scene.setTable(state);
  scene.setArm(o.joints ? *o.joints : motion.home(), o.gripper_width);
  if (o.show_plan) {
    Rng rng(o.seed);
    const Decision decision = makePolicy(*o.show_plan)->decide(state, rng);
    scene.showPlan(decision.action);
    scene.highlight(whatTheGraspTakes(state, decision.action).lifted);
    std::cout << "busboy-render: " << decision.reason << "\n";
  }

  if (o.bench_frames > 0) {
    SimulatedCamera camera(tool.file.intrinsics, tool.file.camera_to_table, CameraNoise{o.noise});
    Rng rng(o.seed);
    const double raw = median(timeFrames(o.bench_frames, [&] { (void)camera.renderRaw(scene); }));
    const double frame =
        median(timeFrames(o.bench_frames, [&] { (void)camera.capture(scene, rng); }));
    OffscreenRenderer overview(o.width, o.height);
    const osg::Matrixd projection =
        osg::Matrixd::perspective(40.0, double(o.width) / o.height, 0.05, 10.0);
    const double over = median(timeFrames(
        o.bench_frames, [&] { (void)overview.render(scene.root(), overviewView(), projection); }));
    std::cout << "busboy-render bench, " << o.bench_frames << " frames each, renderer "
              << overview.context().renderer() << "\n"
              << "camera frame 1280x720, render + read back colour and depth: median "
              << formatFixed(raw, 2) << " ms\n"
              << "camera frame with depth linearised and noise: median " << formatFixed(frame, 2)
              << " ms\n"
              << "overview frame " << o.width << "x" << o.height << ": median "
              << formatFixed(over, 2) << " ms (" << formatFixed(1000.0 / over, 1)
              << " frames per second)\n";
    return 0;
  }
  if (o.view == "camera") {
    SimulatedCamera camera(tool.file.intrinsics, tool.file.camera_to_table, CameraNoise{o.noise});
    Rng rng(mixSeed(o.seed, "camera"));
    writeFrame(*o.out, camera.capture(scene, rng), &state, tool.file.cell.tableware);
    std::cout << "busboy-render: wrote " << *o.out
              << "/color.png, depth.png, camera.json, scene.json\n";
  } else {
    OffscreenRenderer renderer(o.width, o.height);
    renderer.setClearColour(0.86f, 0.88f, 0.91f);
    const RenderedImage image =
        renderer.render(scene.root(), overviewView(),
                        osg::Matrixd::perspective(40.0, double(o.width) / o.height, 0.05, 10.0));
    writeColourPng(*o.out, image.width, image.height, image.color);
    std::cout << "busboy-render: wrote " << *o.out << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const RenderParse parsed = parseRenderOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed.error.empty()) {
    std::cerr << "busboy-render: " << parsed.error << "\n";
    return 2;
  }
  if (parsed.options.help) {
    std::cout << renderHelpText();
    return 0;
  }
  if (parsed.options.version) {
    std::cout << cli::versionText("busboy-render");
    return 0;
  }
  try {
    return run(parsed.options);
  } catch (const std::exception& e) {
    std::cerr << "busboy-render: " << e.what() << "\n";
    return 1;
  }
}
