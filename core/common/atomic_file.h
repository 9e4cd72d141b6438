// Writing a whole file so that a reader sees the old contents or the new, never half of either:
// the text goes to FILE.tmp, which is then renamed over FILE.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace busboy {

// Writes `text` to `path` atomically. Returns nullopt on success, else what failed, to follow the
// path in the caller's message: "cannot open for writing", "write error" or "cannot replace the
// file: REASON" (the temporary file is then removed).
std::optional<std::string> writeFileAtomically(const std::filesystem::path& path,
                                               std::string_view text);

}  // namespace busboy
