#include "recording/recorded_camera.h"

#include "perception/rgbd_frame.h"

namespace busboy {

RecordedCamera::RecordedCamera(const std::filesystem::path& dir, bool loop)
    : index_(readRecording(dir)), loop_(loop) {
  if (index_.frames.empty())
    throw RecordingError(dir.string() + ": the recording has no frames to play");
  intrinsics_ = readFrame(index_.folderOf(0)).intrinsics;
}

DeviceResult RecordedCamera::capture(RgbdFrame& frame, std::chrono::milliseconds) {
  std::size_t i;
  {
    const std::lock_guard lock(mutex_);
    if (next_ >= index_.frames.size()) {
      if (!loop_) {
        return DeviceResult::failed(DeviceStatus::Timeout,
                                    "the recording has no more frames (" +
                                        std::to_string(index_.frames.size()) + " played)");
      }
      next_ = 0;
    }
    i = next_++;
  }
  try {
    frame = readFrame(index_.folderOf(i));
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    status_ = DeviceStatus::Fault;
    return DeviceResult::failed(DeviceStatus::Fault,
                                "recorded frame " + std::to_string(i) + ": " + e.what());
  }
  frame.captured_at = std::chrono::steady_clock::now();
  ++played_;
  const std::lock_guard lock(mutex_);
  status_ = DeviceStatus::Ok;
  return DeviceResult::ok();
}

DeviceStatus RecordedCamera::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

DeviceResult RecordedCamera::resetFault() {
  const std::lock_guard lock(mutex_);
  status_ = DeviceStatus::Ok;
  return DeviceResult::ok();
}

RecordingCamera::RecordingCamera(std::shared_ptr<Camera> inner, const std::filesystem::path& dir)
    : inner_(std::move(inner)), writer_(dir) {}

DeviceResult RecordingCamera::capture(RgbdFrame& frame, std::chrono::milliseconds timeout) {
  DeviceResult r = inner_->capture(frame, timeout);
  if (!r) return r;
  try {
    writer_.add(frame);
  } catch (const std::exception& e) {
    return DeviceResult::failed(DeviceStatus::Fault,
                                std::string("recording the frame: ") + e.what());
  }
  return r;
}

}  // namespace busboy
