// Least-squares circle through points (Kasa's algebraic fit), table frame, metres.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace busboy {

struct Circle {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius = 0.0;
};

// nullopt for fewer than 8 points or points that fit no circle (all on a line).
std::optional<Circle> fitCircle(const std::vector<Eigen::Vector2d>& points);

}  // namespace busboy
