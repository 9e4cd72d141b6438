// The replay of a past run in the console: which decision is on show, its frame read from disk
// off the GUI thread (the latest request wins), and the current detector re-run on it on request.
// It reads the run database and the frames beside it, and holds no engine, station or device: a
// replay cannot send anything to the cell.
#pragma once

#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QObject>

#include "run/cell.h"
#include "run_replay.h"

namespace busboy {

class ReplayController : public QObject {
  Q_OBJECT

 public:
  explicit ReplayController(QObject* parent = nullptr);
  ReplayController(const ReplayController&) = delete;
  ReplayController& operator=(const ReplayController&) = delete;
  ReplayController(ReplayController&&) = delete;
  ReplayController& operator=(ReplayController&&) = delete;
  ~ReplayController() override;

  // Reads run `run` of `database` (its own read connection; nothing is marked or changed).
  // Throws RunLogError naming the file and the run.
  void open(const std::filesystem::path& database, std::int64_t run);
  void close();
  bool active() const { return record_.has_value(); }
  const ReplayRecord& record() const { return *record_; }

  int count() const { return record_ ? static_cast<int>(record_->actions.size()) : 0; }
  int step() const { return step_; }
  void show(int step);  // clamped to [0, count)
  const ReplayStep& current() const { return current_; }
  // The step's frame with its recorded detection and perceived table; null until read.
  std::shared_ptr<const Sighting> sighting() const { return sighting_; }
  bool frameLoading() const { return loading_; }

  // Runs the current detector on the step's frame; perceptionRerun() gives the comparison.
  void rerunPerception();
  const std::vector<std::string>& rerunLines() const { return rerun_lines_; }

 signals:
  void changed();          // the step, its frame or its re-run changed
  void perceptionRerun();  // the comparison is ready (rerunLines, and the new detection shown)

 private:
  std::optional<ReplayRecord> record_;
  int step_ = 0;
  ReplayStep current_;
  std::shared_ptr<const Sighting> sighting_;
  std::vector<std::string> rerun_lines_;
  bool loading_ = false;
  int generation_ = 0;  // a frame read for an older step is dropped
  QFutureWatcher<std::shared_ptr<const RgbdFrame>> frame_reader_;
  QFutureWatcher<std::shared_ptr<const Detection>> detector_;
};

}  // namespace busboy
