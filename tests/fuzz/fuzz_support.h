// What the fuzz targets share: a scratch folder of their own process for inputs that are files,
// writing bytes to a file, and splitting one input into several files.
//
// Several files from one input ("parts"): each part but the last is a 4-byte little-endian
// length and that many bytes; the last part is the rest. A length past the end takes what is
// left, so every input splits and a mutated length only moves the boundary.
// fuzz_seeds.cpp writes the frame folder seed in this form.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace busboy::fuzz {

// $TMPDIR (or /tmp) / busboy-fuzz-<name>-<pid>, created empty on first use and removed at exit.
inline const std::filesystem::path& scratchDir(const char* name) {
  static const std::filesystem::path dir = [name] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d =
        std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
        ("busboy-fuzz-" + std::string(name) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    static const struct Remover {
      std::filesystem::path p;
      ~Remover() {
        std::error_code ec;
        std::filesystem::remove_all(p, ec);
      }
    } remover{d};
    return d;
  }();
  return dir;
}

inline void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();  // the scratch folder must take the input, else nothing is tested
}

inline std::vector<std::string_view> splitParts(const std::uint8_t* data, std::size_t size,
                                                std::size_t parts) {
  std::vector<std::string_view> out;
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  for (std::size_t i = 0; i + 1 < parts; ++i) {
    std::size_t n = 0;
    for (std::size_t b = 0; b < 4; ++b) {
      n |= static_cast<std::size_t>(b < rest.size() ? static_cast<unsigned char>(rest[b]) : 0)
           << (8 * b);
    }
    rest.remove_prefix(std::min<std::size_t>(4, rest.size()));
    n = std::min(n, rest.size());
    out.push_back(rest.substr(0, n));
    rest.remove_prefix(n);
  }
  out.push_back(rest);
  return out;
}

}  // namespace busboy::fuzz
