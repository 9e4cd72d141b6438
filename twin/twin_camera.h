// The twin's Camera device: the simulated D455 looking at the cell scene, which shows the true
// table state the world last set.
#pragma once

#include "cell_scene.h"
#include "devices/devices.h"
#include "simulated_camera.h"

namespace busboy {

class TwinCamera final : public Camera {
 public:
  TwinCamera(CellScene& scene, SimulatedCamera& camera, std::uint64_t seed) : scene_(scene), camera_(camera), rng_(seed) {}

  // What the camera will see: the scene shows it, and frames carry it as their truth.
  void setTruth(const TableState& truth);

  CameraIntrinsics intrinsics() const override { return camera_.intrinsics(); }
  DeviceResult capture(RgbdFrame& frame) override;
  DeviceStatus status() const override { return DeviceStatus::Ok; }

 private:
  CellScene& scene_;
  SimulatedCamera& camera_;
  Rng rng_;
  std::optional<TableState> truth_;
};

}  // namespace busboy
