// What the tools' option tests share for --cell: cell files written for a test, and reading one
// the way every tool does at start-up (cli/cell_option.h).
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <unistd.h>

#include "cli/cell_option.h"

namespace busboy::test {

// A cell file in the temporary folder: the design's cell, then `change` applied to its JSON.
template <typename Change>
std::string writeCellFile(const std::string& name, Change change) {
  nlohmann::json doc = cellFileToJson(defaultCellFile());
  change(doc);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("busboy-" + std::to_string(getpid()) + "-" + name);
  std::ofstream(path) << doc.dump(2);
  return path.string();
}

// What reading the file at start-up says: the CellFileError's message, or "" when it is read.
inline std::string startUpMessage(const std::optional<std::string>& cell_file) {
  try {
    (void)cli::loadToolCell(cell_file);
  } catch (const CellFileError& e) {
    return e.what();
  }
  return "";
}

// A file whose camera has a negative focal length, and the message that names it.
inline std::string badCellFile() {
  return writeCellFile("bad-cell.json",
                       [](nlohmann::json& doc) { doc["camera"]["intrinsics"]["fx"] = -3; });
}
inline std::string badCellMessage(const std::string& path) {
  return path + ": camera.intrinsics.fx: -3 must be positive";
}

}  // namespace busboy::test
