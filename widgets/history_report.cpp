#include "history_report.h"

#include <QtConcurrent>

#include "report_tables.h"
#include "run_report.h"

namespace busboy {

HistoryReporter::HistoryReporter(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, [this] {
    const Outcome o = watcher_.result();
    emit written(o.ok, QString::fromStdString(o.message));
  });
}

HistoryReporter::~HistoryReporter() { watcher_.waitForFinished(); }

bool HistoryReporter::write(const std::filesystem::path& database, const HistoryBrowser& browser,
                            std::optional<std::int64_t> run, const std::filesystem::path& html) {
  if (busy()) return false;
  std::filesystem::path pdf = html;
  pdf.replace_extension(".pdf");
  // Copies: the worker must not read what the GUI thread may change.
  std::vector<RunSummary> runs = browser.runs();
  std::vector<std::size_t> shown = browser.rows();
  const std::string selection = describeFilter(browser.filter());
  watcher_.setFuture(QtConcurrent::run([=]() -> Outcome {
    try {
      const Report report =
          run ? runReport(database, *run) : selectionReport(runs, shown, selection, database);
      writeHtml(report, html);
      const int pages = writePdf(report, pdf);
      return {true, "report written: " + html.string() + " and " + pdf.string() + " (" +
                        std::to_string(pages) + (pages == 1 ? " page)" : " pages)")};
    } catch (const std::exception& e) {
      return {false, std::string("cannot write the report: ") + e.what()};
    }
  }));
  return true;
}

}  // namespace busboy
