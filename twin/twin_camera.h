// The twin's Camera device: the simulated D455 looking at the cell scene, which shows the table
// state the simulated world last set. Faults can be injected to rehearse them.
#pragma once

#include <mutex>

#include "cell_scene.h"
#include "devices/devices.h"
#include "simulated_camera.h"

namespace busboy {

class TwinCamera final : public Camera {
 public:
  // The scene and the camera must outlive the device; `seed` seeds its noise.
  TwinCamera(CellScene& scene, SimulatedCamera& camera, std::uint64_t seed)
      : scene_(scene), camera_(camera), rng_(seed) {}

  // What the camera will see from now on.
  void setTruth(const TableState& truth);

  CameraIntrinsics intrinsics() const override { return camera_.intrinsics(); }
  // Renders on the calling thread (which must be the one the scene's GL context belongs to).
  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override;
  DeviceResult resetFault() override;

  // Every capture from now on fails with `status` (Timeout: no frame within the timeout;
  // ConnectionLost: the USB link dropped) until resetFault.
  void injectFault(DeviceStatus status);
  // The next `frames` captures succeed but deliver a frame cut short in transfer: the depth image
  // ends after its first half, as a USB transfer that broke off leaves it. The detector refuses
  // such a frame (FrameError), which the run reports as a camera fault ("bad frame: ...").
  void corruptNextFrames(int frames);

 private:
  CellScene& scene_;
  SimulatedCamera& camera_;
  Rng rng_;
  mutable std::mutex mutex_;
  DeviceStatus fault_ = DeviceStatus::Ok;
  int corrupt_frames_ = 0;
};

}  // namespace busboy
