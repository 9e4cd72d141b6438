// Reports of the run history: the filtered selection (the paper's Table I over it, the charts,
// every run named) or one run (its figures, its timeline, its events and the frames of its
// failures), as a self-contained HTML file (images inline) and as PDF (QTextDocument through
// QPdfWriter, A4). Made with no window: QtGui only, so busboy-eval's machines can make them too.
//
// Threading: a report may be made and written on any one thread (QTextDocument and QPdfWriter
// are reentrant), so the console writes it off the GUI thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <QImage>

#include "run_summary.h"

namespace busboy {

struct ReportImage {
  std::string name;  // as the HTML's <img src> names it
  QImage image;
};

struct Report {
  std::string title;
  std::string html;  // a whole document; images by name
  std::vector<ReportImage> images;
};

// `selection` says how the runs were chosen ("policy consolidate, Tier 2, batch runs").
Report selectionReport(const std::vector<RunSummary>& runs, const std::vector<std::size_t>& shown,
                       const std::string& selection, const std::filesystem::path& database);
// Throws RunLogError naming the file when there is no run `run`.
Report runReport(const std::filesystem::path& database, std::int64_t run);

// Throw HistoryError naming the file when it cannot be written.
void writeHtml(const Report& report, const std::filesystem::path& file);
int writePdf(const Report& report, const std::filesystem::path& file);  // the pages written

// Text made safe inside HTML.
std::string escapeHtml(const std::string& text);

}  // namespace busboy
