#include "cli/build_info.h"

#include "kinematics/urdf_robot.h"

namespace busboy::cli {

std::string_view version() { return BUSBOY_VERSION; }

std::string versionText(std::string_view tool) {
  return std::string(tool) + " " + std::string(version()) + " (git " + std::string(gitRevision()) +
         ")\nresources: " + resourceDirectory().string() + "\n";
}

}  // namespace busboy::cli
