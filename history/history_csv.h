// The filtered runs as CSV (RFC 4180: a header row, CRLF line ends, a field with a comma, a
// quote or a line break in double quotes with its quotes doubled). Numbers are written in full
// (the shortest text that reads back the same double), locale-independent; times are the log's
// ISO 8601 UTC text; a figure not known yet is an empty field.
#pragma once

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "run_summary.h"

namespace busboy {

// One field, quoted when it must be.
std::string csvField(std::string_view text);
// The header's column names: id, started_at, ..., then one count column per primitive and skipped.
std::vector<std::string> csvColumns();
// runs[rows[0]], runs[rows[1]], ... after the header.
void writeRunsCsv(std::ostream& out, const std::vector<RunSummary>& runs,
                  const std::vector<std::size_t>& rows);
// The same into `path` (replaced). Throws HistoryError naming the file when it cannot be written.
void exportRunsCsv(const std::filesystem::path& path, const std::vector<RunSummary>& runs,
                   const std::vector<std::size_t>& rows);

}  // namespace busboy
