// Shared by the run's tests: simulated cells (devices paced or not, truth or a fake camera), an
// observer that records what the run reports, and bounded waits.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <vector>

#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "run/clearing_run.h"
#include "sim/simulated_cell.h"

namespace busboy::test {

inline std::shared_ptr<const CellMotion> cellMotion() {
  static const auto m = std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
  return m;
}

inline const OutcomeSimulator& exactWorld() {
  static const OutcomeSimulator sim(defaultPlanningModel(), NoiseModel::off());
  return sim;
}

// The simulated arm and gripper; `pace` > 0 makes a simulated second take `pace` real seconds.
inline std::unique_ptr<SimulatedCell> deviceCell(const TableState& scene, std::uint64_t seed,
                                                 double pace = 0.0,
                                                 std::shared_ptr<Camera> camera = nullptr) {
  SimulatedCellOptions o;
  o.motion = cellMotion();
  o.real_time_factor = pace;
  o.camera = std::move(camera);
  return std::make_unique<SimulatedCell>(scene, exactWorld(), seed, std::move(o));
}

inline RunSettings settingsFor(RunMode mode, std::uint64_t seed = 3) {
  RunSettings s;
  s.mode = mode;
  s.seed = seed;
  s.rules = &defaultPlanningModel();
  return s;
}

// Records every transition and step; thread-safe to read while the run goes on.
class Recorder final : public RunObserver {
 public:
  void transitioned(const RunTransition& t) override {
    const std::lock_guard lock(mutex_);
    transitions_.push_back(t);
  }
  void stepped(int, const StepProgress& p) override {
    const std::lock_guard lock(mutex_);
    steps_.push_back(p.step->label);
  }
  std::vector<RunState> states() const {
    const std::lock_guard lock(mutex_);
    std::vector<RunState> out;
    for (const RunTransition& t : transitions_) out.push_back(t.to);
    return out;
  }
  std::vector<RunTransition> transitions() const {
    const std::lock_guard lock(mutex_);
    return transitions_;
  }
  std::size_t stepCount() const {
    const std::lock_guard lock(mutex_);
    return steps_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::vector<RunTransition> transitions_;
  std::vector<std::string> steps_;
};

constexpr std::chrono::milliseconds kWait{20000};  // bounded: a stuck run fails the test

inline bool reaches(const ClearingRun& run, RunState s) {
  return run.waitUntil([s](const RunSnapshot& now) { return now.state == s; }, kWait);
}

}  // namespace busboy::test
