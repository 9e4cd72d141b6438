// Fuzz target: a URDF given with --urdf (kinematics/urdf_robot.h), written to a scratch file and
// loaded as the tools load it, its meshes searched in a folder of empty stand-ins for the official
// ur_description's and in the project's resources (the loader only checks that meshes exist).
// A bug: anything but UrdfError escaping loadUrdfRobot, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "kinematics/urdf_robot.h"

namespace {

namespace fs = std::filesystem;

const std::vector<fs::path>& meshPath() {
  static const std::vector<fs::path> path = [] {
    const fs::path stubs = busboy::fuzz::scratchDir("urdf") / "meshes-root";
    for (const char* arm : {"ur5", "ur5e"}) {
      for (const char* part :
           {"base", "shoulder", "upperarm", "forearm", "wrist1", "wrist2", "wrist3"}) {
        const fs::path dir = stubs / "meshes" / arm / "visual";
        fs::create_directories(dir);
        busboy::fuzz::writeFile(dir / (std::string(part) + ".dae"), "");
      }
    }
    return std::vector<fs::path>{stubs, BUSBOY_FUZZ_RESOURCES};
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<fs::path>& search = meshPath();
  const fs::path file = busboy::fuzz::scratchDir("urdf") / "robot.urdf";
  busboy::fuzz::writeFile(file, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const busboy::UrdfRobot robot = busboy::loadUrdfRobot(file, search);
    (void)busboy::linkPoses(robot, busboy::armJointValues(busboy::JointVector{}));
  } catch (const busboy::UrdfError&) {
  }
  return 0;
}
