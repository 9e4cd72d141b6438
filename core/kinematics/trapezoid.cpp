#include "kinematics/trapezoid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace busboy {

Trapezoid::Trapezoid(double distance, double acceleration, double speed)
    : distance_(distance), acceleration_(acceleration) {
  if (!(distance >= 0.0) || !std::isfinite(distance)) {
    throw std::invalid_argument("trapezoid: distance must be finite and >= 0, got " +
                                std::to_string(distance));
  }
  if (!(acceleration > 0.0) || !(speed > 0.0)) {
    throw std::invalid_argument("trapezoid: acceleration and speed must be > 0, got a=" +
                                std::to_string(acceleration) + ", v=" + std::to_string(speed));
  }
  if (distance >= speed * speed / acceleration) {
    peak_ = speed;
    ramp_ = speed / acceleration;
    duration_ = distance / speed + ramp_;
  } else {
    peak_ = std::sqrt(acceleration * distance);
    ramp_ = peak_ / acceleration;
    duration_ = 2.0 * ramp_;
  }
}

double Trapezoid::positionAt(double t) const {
  t = std::clamp(t, 0.0, duration_);
  if (t <= ramp_) return 0.5 * acceleration_ * t * t;
  const double ramp_distance = 0.5 * acceleration_ * ramp_ * ramp_;
  if (t <= duration_ - ramp_) return ramp_distance + peak_ * (t - ramp_);
  const double remaining = duration_ - t;
  return distance_ - 0.5 * acceleration_ * remaining * remaining;
}

}  // namespace busboy
