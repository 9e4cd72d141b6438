#include "common/atomic_file.h"

#include <fstream>
#include <system_error>

namespace busboy {

std::optional<std::string> writeFileAtomically(const std::filesystem::path& path,
                                               std::string_view text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot open for writing";
    out << text;
    out.flush();
    if (!out) return "write error";
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temporary, ec);
    return "cannot replace the file: " + reason;
  }
  return std::nullopt;
}

}  // namespace busboy
