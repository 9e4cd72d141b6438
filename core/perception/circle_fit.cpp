#include "perception/circle_fit.h"

#include <cmath>

#include <Eigen/QR>

namespace busboy {

std::optional<Circle> fitCircle(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 8) return std::nullopt;
  // Centred on the mean, so the normal equations stay well conditioned far from the origin.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q = points[i] - mean;
    const auto row = static_cast<Eigen::Index>(i);
    a(row, 0) = q.x();
    a(row, 1) = q.y();
    a(row, 2) = 1.0;
    b(row) = -q.squaredNorm();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-9);
  if (qr.rank() < 3) return std::nullopt;  // collinear: no circle through them
  const Eigen::Vector3d x = qr.solve(b);
  const Eigen::Vector2d centre(-0.5 * x(0), -0.5 * x(1));
  const double r2 = centre.squaredNorm() - x(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return std::nullopt;
  return Circle{centre + mean, std::sqrt(r2)};
}

}  // namespace busboy
