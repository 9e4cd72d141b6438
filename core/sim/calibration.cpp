#include "sim/calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/kinematic_time_model.h"
#include "sim/paper_table.h"

namespace busboy {

Calibration calibrateActionOverhead(const std::vector<EvaluationRow>& rows) {
  struct Point {
    const EvaluationRow* row;
    double paper;
  };
  std::vector<Point> points;
  for (const EvaluationRow& row : rows) {
    if (row.policy != "random") continue;
    if (const auto paper = paperRow(row.tier, "random")) points.push_back({&row, paper->time_s});
  }
  if (points.empty()) {
    throw std::invalid_argument(
        "calibration needs Random's rows on at least one of the paper's tiers");
  }
  const auto worst = [&](double s) {
    double w = 0.0;
    for (const Point& p : points)
      w = std::max(w, std::abs((p.row->time_s + s * p.row->actions) / p.paper - 1.0));
    return w;
  };
  // The largest error is convex and piecewise linear in s: a ternary search finds its minimum.
  double lo = 0.0;
  double hi = 60.0;
  for (int i = 0; i < 200; ++i) {
    const double a = lo + (hi - lo) / 3.0;
    const double b = hi - (hi - lo) / 3.0;
    if (worst(a) <= worst(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  Calibration c;
  c.overhead_s = 0.5 * (lo + hi);
  c.worst_error = worst(c.overhead_s);
  for (const Point& p : points) {
    const double predicted = p.row->time_s + c.overhead_s * p.row->actions;
    c.tiers.push_back({p.row->tier, predicted, p.paper, predicted / p.paper - 1.0});
  }
  return c;
}

Calibration calibrateOnRandom(const std::vector<SceneSet>& sets, EvaluationSettings settings,
                              const PlanningModel& model,
                              const std::shared_ptr<const CellMotion>& motion) {
  settings.policies = {"random"};
  settings.optimum = false;
  KinematicTimeModel::Parameters zero;
  zero.sensing_s = 0.0;
  return calibrateActionOverhead(evaluate(sets, settings, model, KinematicTimeModel(motion, zero)));
}

}  // namespace busboy
