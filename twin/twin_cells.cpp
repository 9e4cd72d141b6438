#include "twin_cells.h"

#include "recording/recorded_camera.h"

namespace busboy {

std::unique_ptr<SimulatedCell> perceivingTwinCell(CameraRig& rig,
                                                  std::shared_ptr<const CellMotion> motion,
                                                  const KinematicTimeModel::Parameters& overheads,
                                                  const TableState& scene, std::uint64_t seed,
                                                  const OutcomeSimulator& simulator,
                                                  const TwinCellOptions& twin) {
  std::shared_ptr<TwinCamera> twin_camera =
      twin.camera ? nullptr : rig.camera(mixSeed(seed, "observer"));
  std::shared_ptr<Camera> camera = twin.camera ? twin.camera : std::shared_ptr<Camera>(twin_camera);
  if (!twin.record_to.empty()) camera = std::make_shared<RecordingCamera>(camera, twin.record_to);
  SimulatedCellOptions options;
  options.motion = std::move(motion);
  options.overheads = overheads;
  options.real_time_factor = twin.real_time_factor;
  options.camera = camera;
  // The detector looks for the cell's own tableware, table and camera (a cell file's, not the
  // design's).
  options.perception.cell = simulator.model().cell;
  if (twin_camera)
    options.show = [twin_camera](const TableState& truth) { twin_camera->setTruth(truth); };
  options.record_world = twin.record_world;
  options.devices_arm = twin.arm;
  options.devices_gripper = twin.gripper;
  return std::make_unique<SimulatedCell>(scene, simulator, seed, std::move(options));
}

CellFactory perceivingTwinCells(std::shared_ptr<const CellMotion> motion,
                                const KinematicTimeModel::Parameters& overheads,
                                const CameraRigOptions& rig, const CellParameters& cell) {
  return [motion = std::move(motion), overheads, rig, cell](
             const TableState& scene, std::uint64_t seed,
             const OutcomeSimulator& simulator) -> std::unique_ptr<Cell> {
    thread_local std::unique_ptr<CameraRig> thread_rig;
    if (!thread_rig) thread_rig = std::make_unique<CameraRig>(rig, cell);
    return perceivingTwinCell(*thread_rig, motion, overheads, scene, seed, simulator);
  };
}

}  // namespace busboy
