#include "twin_cells.h"

namespace busboy {

CellFactory perceivingTwinCells(std::shared_ptr<const CellMotion> motion, const KinematicTimeModel::Parameters& overheads,
                                const CameraRigOptions& rig) {
  return [motion = std::move(motion), overheads, rig](const TableState& scene, std::uint64_t seed,
                                                       const OutcomeSimulator& simulator) -> std::unique_ptr<Cell> {
    thread_local std::unique_ptr<CameraRig> thread_rig;
    if (!thread_rig) thread_rig = std::make_unique<CameraRig>(rig);
    std::shared_ptr<TwinCamera> camera = thread_rig->camera(mixSeed(seed, "observer"));
    SimulatedCellOptions options;
    options.motion = motion;
    options.overheads = overheads;
    options.camera = camera;
    options.show = [camera](const TableState& truth) { camera->setTruth(truth); };
    options.record_world = false;
    return std::make_unique<SimulatedCell>(scene, simulator, seed, std::move(options));
  };
}

}  // namespace busboy
