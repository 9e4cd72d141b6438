// Calibrating the time model's per-action overhead against the paper's Table I.
//
// A policy's predicted time is linear in an overhead added to every action:
// t(s) = t(0) + s * actions. Given Random's rows evaluated with no overhead, this finds the s that
// minimises the largest relative error against the paper's Random times over the tiers present.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "execution/cell_motion.h"
#include "sim/evaluation.h"

namespace busboy {

struct CalibratedTier {
  std::string tier;
  double predicted_s = 0.0;  // with the fitted overhead
  double paper_s = 0.0;
  double relative_error = 0.0;  // predicted / paper - 1
};

struct Calibration {
  double overhead_s = 0.0;   // per action
  double worst_error = 0.0;  // largest |relative_error|
  std::vector<CalibratedTier> tiers;
};

// Uses the rows whose policy is "random" and whose tier is in the paper's table; throws
// std::invalid_argument when there is none.
Calibration calibrateActionOverhead(const std::vector<EvaluationRow>& zero_overhead_rows);

// busboy-eval --calibrate's fit, whole: Random alone evaluated on `sets` with the kinematic time
// model's default parameters but no per-action overhead (sensing_s = 0), then the fit above.
// `settings` gives the noise, threads and episode options; its policies and its optimum are
// dropped, since the fit reads only Random's times and every scene's optimum would be most of
// the work.
Calibration calibrateOnRandom(const std::vector<SceneSet>& sets, EvaluationSettings settings,
                              const PlanningModel& model,
                              const std::shared_ptr<const CellMotion>& motion);

}  // namespace busboy
