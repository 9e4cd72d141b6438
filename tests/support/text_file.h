// Shared by the test suites: a whole file read into a string, and a string written as a file.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace busboy::test {

// The file's bytes; empty when it cannot be read (the test's own checks then fail on content).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Writes `text` as the whole file, making its folder first.
inline void writeText(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace busboy::test
