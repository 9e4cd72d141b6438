// Cameras over recordings (recording.h):
//  - RecordedCamera plays one back, a frame per capture in the recorded order, stamped with the
//    time of capture; at the end it reports Timeout ("no more frames"), or starts again when
//    looping. A frame folder that cannot be read is a Fault naming it, and the next capture goes
//    on with the frame after it.
//  - RecordingCamera is any camera that also writes every frame it gives into a recording, so
//    a run can be recorded as it goes (busboy --record DIR).
// Threading: as devices.h says; capture() from one thread at a time.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "devices/devices.h"
#include "recording/recording.h"

namespace busboy {

class RecordedCamera final : public Camera {
 public:
  // Reads the index and the first frame (for the intrinsics); throws RecordingError (or
  // FrameError) naming what is wrong, and for a recording with no frames.
  explicit RecordedCamera(const std::filesystem::path& dir, bool loop = false);

  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override;
  DeviceResult resetFault() override;

  const RecordingIndex& index() const { return index_; }
  int played() const { return played_.load(); }  // frames given so far

 private:
  RecordingIndex index_;
  bool loop_;
  CameraIntrinsics intrinsics_;
  mutable std::mutex mutex_;
  std::size_t next_ = 0;
  DeviceStatus status_ = DeviceStatus::Ok;
  std::atomic<int> played_{0};
};

class RecordingCamera final : public Camera {
 public:
  // `inner` gives the frames; they are also written into a new recording at `dir` (throws what
  // RecordingWriter throws).
  RecordingCamera(std::shared_ptr<Camera> inner, const std::filesystem::path& dir);

  CameraIntrinsics intrinsics() const override { return inner_->intrinsics(); }
  // The inner camera's frame; a frame that cannot be written is a Fault naming the file (the run
  // stops rather than go on unrecorded).
  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override { return inner_->status(); }
  DeviceResult resetFault() override { return inner_->resetFault(); }
  int recorded() const { return writer_.frames(); }

 private:
  std::shared_ptr<Camera> inner_;
  RecordingWriter writer_;
};

}  // namespace busboy
