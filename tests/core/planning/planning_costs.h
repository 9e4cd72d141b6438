// Costs for the consolidate planner's tests: the project's time models behind the planner's
// interface, built once.
#pragma once

#include <memory>

#include "kinematics/robot_model.h"
#include "planning/action_cost.h"
#include "planning/clearing_planner.h"
#include "scene_builders.h"
#include "sim/kinematic_time_model.h"
#include "sim/time_model_cost.h"

namespace busboy::test {

inline const KinematicTimeModel& kinematicTime() {
  static const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), model().cell),
      KinematicTimeModel::Parameters{});
  return time;
}
// The bin 5 s away each way, as in the paper's appendix.
inline const KinematicTimeModel& farBinTime() {
  KinematicTimeModel::Parameters p;
  p.bin_delay_s = 5.0;
  static const KinematicTimeModel time(
      std::make_shared<const CellMotion>(defaultCellRobot(), model().cell), p);
  return time;
}
inline const TimeModelCost& farBinCost() {
  static const TimeModelCost cost(farBinTime(), model(), NoiseModel::off());
  return cost;
}
inline const SimpleTimeModel& simpleTime() {
  static const SimpleTimeModel time;
  return time;
}
inline const TimeModelCost& kinematicCost(bool noise) {
  static const TimeModelCost on(kinematicTime(), model(), NoiseModel{});
  static const TimeModelCost off(kinematicTime(), model(), NoiseModel::off());
  return noise ? on : off;
}
inline const TimeModelCost& simpleCost(bool noise) {
  static const TimeModelCost on(simpleTime(), model(), NoiseModel{});
  static const TimeModelCost off(simpleTime(), model(), NoiseModel::off());
  return noise ? on : off;
}

// The least time planClearing finds over `candidates`, with the simple time model and noise off.
inline double leastSeconds(const TableState& scene, const CandidateOptions& candidates) {
  PlannerOptions options;
  options.candidates = candidates;
  return planClearing(scene, model(), simpleCost(false), options).expected_seconds;
}

}  // namespace busboy::test
