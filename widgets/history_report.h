// Writes a report of the history (report/run_report.h) off the GUI thread: the selected run's
// when one run is selected in the History dock, else the filtered runs', as HTML and, beside
// it, as PDF. The window shows the progress and the outcome; the report is made from a copy of
// what the dock shows, so the dock can change meanwhile.
#pragma once

#include <filesystem>
#include <string>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "history_browser.h"

namespace busboy {

class HistoryReporter : public QObject {
  Q_OBJECT

 public:
  explicit HistoryReporter(QObject* parent = nullptr);
  HistoryReporter(const HistoryReporter&) = delete;
  HistoryReporter& operator=(const HistoryReporter&) = delete;
  HistoryReporter(HistoryReporter&&) = delete;
  HistoryReporter& operator=(HistoryReporter&&) = delete;
  ~HistoryReporter() override;  // waits for a report being written

  // `html`: the HTML file; the PDF goes beside it (.pdf). `run`: one run's report, else the
  // browser's shown runs. False (nothing started) while another report is being written.
  bool write(const std::filesystem::path& database, const HistoryBrowser& browser,
             std::optional<std::int64_t> run, const std::filesystem::path& html);
  bool busy() const { return watcher_.isRunning(); }

 signals:
  // ok: both files written; message: what was written, or why not.
  void written(bool ok, const QString& message);

 private:
  struct Outcome {
    bool ok = false;
    std::string message;
  };
  QFutureWatcher<Outcome> watcher_;
};

}  // namespace busboy
