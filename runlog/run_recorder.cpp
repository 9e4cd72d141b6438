#include "run_recorder.h"

#include "frame_store.h"
#include "model/scene_file.h"
#include "perception/detection_file.h"
#include "planning/action.h"
#include "run_log.h"

namespace busboy {

RunRecorder::RunRecorder(RunLog& log, std::int64_t run, FrameStore* frames, const Arm* arm,
                         ErrorSink on_error)
    : log_(log), run_(run), frames_(frames), arm_(arm), on_error_(std::move(on_error)) {}

template <typename F>
void RunRecorder::write(const char* what, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    if (on_error_) on_error_(std::string("run log: ") + what + ": " + e.what());
  }
}

double RunRecorder::runSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void RunRecorder::transitioned(const RunTransition& t) {
  std::optional<RunEventKind> kind;
  if (t.to == RunState::Faulted) {
    kind = RunEventKind::Fault;
  } else if (t.to == RunState::Paused) {
    kind = t.from == RunState::Faulted ? RunEventKind::Acknowledge : RunEventKind::Pause;
  } else if (t.to == RunState::Aborted) {
    kind = RunEventKind::Abort;
  } else if (t.from == RunState::Paused) {
    kind = RunEventKind::Resume;
  }
  if (!kind) return;
  const std::string text = std::string(toString(t.from)) + " -> " + std::string(toString(t.to)) +
                           (t.why.empty() ? "" : ": " + t.why);
  write("the event", [&] { log_.recordEvent(run_, *kind, runSeconds(), text); });
}

void RunRecorder::perceived(const Sighting& s) {
  if (!s.frame || !s.detection) return;
  const int seq = next_frame_++;
  frame_ = seq;
  write("the frame", [&] {
    LoggedFrame f;
    f.seq = seq;
    f.camera = cameraJson(*s.frame);
    f.detections = detectionToText(*s.detection);
    f.perceived = serializeScene(s.table);
    if (frames_) f.folder = frames_->store(run_, seq, s.frame);
    log_.recordFrame(run_, f);
  });
  noteWrittenFrames();
}

void RunRecorder::decided(const Decision&, std::optional<double>) {
  if (arm_) arm_q_ = arm_->state().joints;
}

void RunRecorder::skipped(const SkippedAction& s) {
  write("the skip", [&] {
    log_.recordSkip(run_, s, frame_);
    log_.recordEvent(
        run_, RunEventKind::Skip, runSeconds(),
        "skipped action " + std::to_string(s.index + 1) + ": " + describe(s.decision.action));
  });
}

void RunRecorder::actionEnded(const ActionRecord& record, const RunMetrics&) {
  write("the action", [&] { log_.recordAction(run_, record, frame_, arm_q_, run_time_s_); });
  run_time_s_ += record.measured_s;
  noteWrittenFrames();
}

void RunRecorder::noteWrittenFrames() {
  if (!frames_) return;
  for (const FrameStore::Written& w : frames_->takeWritten()) {
    if (!w.error.empty()) {
      if (on_error_) on_error_("run log: frame " + std::to_string(w.seq) + ": " + w.error);
      continue;
    }
    write("the frame's size", [&] { log_.setFrameBytes(w.run, w.seq, w.bytes); });
  }
}

void RunRecorder::finish() {
  if (!frames_) return;
  frames_->flush();
  noteWrittenFrames();
}

}  // namespace busboy
