#include "replay_controller.h"

#include <QtConcurrent>

#include "perception/rgbd_frame.h"
#include "perception/tracker.h"

namespace busboy {
namespace {

// The step's sighting as the camera view takes it: the recorded detection, its items named as
// the run named them (the perceived table, as the tracker's state).
std::shared_ptr<const Sighting> sightingOf(const ReplayStep& step,
                                           std::shared_ptr<const RgbdFrame> frame,
                                           std::shared_ptr<const Detection> detection) {
  auto s = std::make_shared<Sighting>();
  s->frame = std::move(frame);
  s->detection = std::move(detection);
  if (step.perceived) {
    s->table = *step.perceived;
    auto tracked = std::make_shared<TrackResult>();
    tracked->state = *step.perceived;
    s->tracked = std::move(tracked);
  }
  return s;
}

}  // namespace

ReplayController::ReplayController(QObject* parent) : QObject(parent) {
  connect(&frame_reader_, &QFutureWatcherBase::finished, this, [this] {
    const int generation = frame_reader_.property("generation").toInt();
    if (generation != generation_) return;  // read for a step no longer on show
    loading_ = false;
    std::shared_ptr<const RgbdFrame> frame = frame_reader_.result();
    if (!frame)
      current_.problems.push_back("the frame's images could not be read from " +
                                  current_.frame_folder.string());
    sighting_ = sightingOf(current_, std::move(frame), current_.detection);
    emit changed();
  });
  connect(&detector_, &QFutureWatcherBase::finished, this, [this] {
    if (detector_.property("generation").toInt() != generation_) return;
    const std::shared_ptr<const Detection> now = detector_.result();
    rerun_lines_.clear();
    if (!now) {
      rerun_lines_.push_back("the current detector could not read this frame");
    } else {
      rerun_lines_ =
          current_.detection
              ? compareDetections(*current_.detection, *now)
              : std::vector<std::string>{"current detector: " + std::to_string(now->items.size()) +
                                         " items; nothing was recorded to compare with"};
      // The new detection over the same frame; its items keep the detector's own names.
      auto s = std::make_shared<Sighting>(*sighting_);
      s->detection = now;
      s->tracked.reset();
      s->table = now->state;
      sighting_ = std::move(s);
    }
    emit perceptionRerun();
    emit changed();
  });
}

ReplayController::~ReplayController() {
  frame_reader_.waitForFinished();
  detector_.waitForFinished();
}

void ReplayController::open(const std::filesystem::path& database, std::int64_t run) {
  ReplayRecord record;
  {
    const RunDatabase db(database);
    record = loadReplay(db, run);
  }
  record_ = std::move(record);
  step_ = -1;
  show(0);
}

void ReplayController::close() {
  ++generation_;
  record_.reset();
  sighting_.reset();
  current_ = ReplayStep{};
  rerun_lines_.clear();
  loading_ = false;
  emit changed();
}

void ReplayController::show(int step) {
  if (!record_) return;
  step = std::clamp(step, 0, count() - 1);
  if (step == step_) return;
  step_ = step;
  ++generation_;
  current_ = replayStep(*record_, step_);
  rerun_lines_.clear();
  // The detection and the table show at once; the images follow when read.
  sighting_ = sightingOf(current_, nullptr, current_.detection);
  loading_ = !current_.frame_folder.empty();
  if (loading_) {
    const std::filesystem::path folder = current_.frame_folder;
    frame_reader_.setProperty("generation", generation_);
    frame_reader_.setFuture(QtConcurrent::run([folder]() -> std::shared_ptr<const RgbdFrame> {
      try {
        return std::make_shared<const RgbdFrame>(readFrame(folder));
      } catch (const std::exception&) {
        return nullptr;
      }
    }));
  }
  emit changed();
}

void ReplayController::rerunPerception() {
  if (!sighting_ || !sighting_->frame) {
    rerun_lines_ = {"no frame to run the detector on"};
    emit perceptionRerun();
    return;
  }
  std::shared_ptr<const RgbdFrame> frame = sighting_->frame;
  detector_.setProperty("generation", generation_);
  detector_.setFuture(QtConcurrent::run([frame]() -> std::shared_ptr<const Detection> {
    try {
      return std::make_shared<const Detection>(detectItems(*frame));
    } catch (const std::exception&) {
      return nullptr;
    }
  }));
}

}  // namespace busboy
