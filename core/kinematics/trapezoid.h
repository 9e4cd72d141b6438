// The trapezoidal velocity profile of URScript moves: accelerate at a, cruise at v, decelerate
// at a; when the distance is too short to reach v, a triangle with peak sqrt(a * distance).
// Distances in m or rad, speeds per second, accelerations per second squared.
#pragma once

namespace busboy {

class Trapezoid {
 public:
  // distance >= 0, acceleration > 0, speed > 0 (std::invalid_argument otherwise).
  Trapezoid(double distance, double acceleration, double speed);

  double distance() const { return distance_; }
  double duration() const { return duration_; }
  double peakSpeed() const { return peak_; }
  double accelerationTime() const { return ramp_; }
  // Distance covered after t seconds, clamped to [0, duration].
  double positionAt(double t) const;

 private:
  double distance_;
  double acceleration_;
  double peak_;
  double ramp_;
  double duration_;
};

}  // namespace busboy
