// What every tool prints on --version: the project's version, the revision it was built from
// and where it takes its resources from.
#include <gtest/gtest.h>

#include "cli/build_info.h"
#include "kinematics/urdf_robot.h"

namespace busboy::cli {
namespace {

TEST(BuildInfo, VersionTextNamesTheToolVersionRevisionAndResources) {
  EXPECT_EQ(version(), BUSBOY_VERSION);
  EXPECT_FALSE(gitRevision().empty());
  const std::string text = versionText("busboy-eval");
  EXPECT_EQ(text, "busboy-eval " + std::string(version()) + " (git " + std::string(gitRevision()) +
                      ")\nresources: " + resourceDirectory().string() + "\n");
}

TEST(BuildInfo, TheRevisionIsTheCheckoutsWhenBuiltFromOne) {
  // Built from this tree, which is a git checkout in development and CI: a revision, not "unknown".
  if (!std::filesystem::exists(std::filesystem::path(BUSBOY_SOURCE_DIR) / ".git"))
    GTEST_SKIP() << "not built from a git checkout";
  EXPECT_NE(gitRevision(), "unknown");
  EXPECT_GE(gitRevision().size(), 7u);
}

}  // namespace
}  // namespace busboy::cli
