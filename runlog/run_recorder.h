// Writes one run into the run log as it goes: each action as it ends (with the frame it was
// decided on, the arm's joints when it began and its start in run time), each skip, each frame
// a decision was made on (rows here, images through a FrameStore), and the events an operator
// and the devices cause (faults, pauses, resumes, acknowledgements, skips, aborts).
//
// Threading: an observer of ClearingRun, called on the run's thread, the thread that made the
// log. A write that fails must not stop the robot: it is reported through `on_error` and the run
// goes on.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "devices/devices.h"
#include "run/clearing_run.h"

namespace busboy {

class FrameStore;
class RunLog;

class RunRecorder final : public RunObserver {
 public:
  using ErrorSink = std::function<void(const std::string&)>;
  // `frames` (may be null: no images kept) and `arm` (may be null) must outlive the recorder.
  RunRecorder(RunLog& log, std::int64_t run, FrameStore* frames, const Arm* arm,
              ErrorSink on_error);
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;
  RunRecorder(RunRecorder&&) = delete;
  RunRecorder& operator=(RunRecorder&&) = delete;
  ~RunRecorder() override = default;

  void transitioned(const RunTransition& t) override;
  void perceived(const Sighting& s) override;
  void decided(const Decision& d, std::optional<double> predicted_s) override;
  void skipped(const SkippedAction& s) override;
  void actionEnded(const ActionRecord& record, const RunMetrics& so_far) override;

  // Waits for the frames' images and notes their sizes; call when the run is over.
  void finish();
  int framesRecorded() const { return next_frame_; }

 private:
  template <typename F>
  void write(const char* what, F&& f);
  double runSeconds() const;
  void noteWrittenFrames();

  RunLog& log_;
  std::int64_t run_;
  FrameStore* frames_;
  const Arm* arm_;
  ErrorSink on_error_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  int next_frame_ = 0;
  std::optional<int> frame_;          // the latest frame: the one the next decision is made on
  std::optional<JointVector> arm_q_;  // the arm's joints at the latest decision
  double run_time_s_ = 0.0;           // the ended actions' measured time
};

}  // namespace busboy
