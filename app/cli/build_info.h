// What the tools say of themselves on --version: the project's version, the git revision they
// were built from, and where they take their resources (URDFs, meshes, cells) from.
#pragma once

#include <string>
#include <string_view>

namespace busboy::cli {

// The project's version, "0.1.0" (CMake's PROJECT_VERSION).
std::string_view version();

// The commit the build was made from, as `git describe --always --dirty` prints it ("63e5216",
// "63e5216-dirty" when the tree had changes), written when the tools are built; "unknown" when
// they were built outside a git checkout.
std::string_view gitRevision();

// The --version text, e.g.
//   busboy-eval 0.1.0 (git 63e5216)
//   resources: /usr/share/busboy
// The first line is what help2man reads for the man pages.
std::string versionText(std::string_view tool);

}  // namespace busboy::cli
