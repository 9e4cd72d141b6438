#include "perception/item_detector.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/format.h"

namespace busboy {
namespace {

// Least-squares circle through points (Kasa's algebraic fit): centre and radius.
bool fitCircle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d& centre, double& radius) {
  if (points.size() < 8) return false;
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    a(static_cast<Eigen::Index>(i), 0) = points[i].x();
    a(static_cast<Eigen::Index>(i), 1) = points[i].y();
    a(static_cast<Eigen::Index>(i), 2) = 1.0;
    b(static_cast<Eigen::Index>(i)) = -(points[i].squaredNorm());
  }
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  centre = Eigen::Vector2d(-0.5 * x(0), -0.5 * x(1));
  const double r2 = centre.squaredNorm() - x(2);
  if (!(r2 > 0.0)) return false;
  radius = std::sqrt(r2);
  return true;
}

std::string at(const Eigen::Vector2d& p) { return formatPoint(p.x(), p.y()); }

}  // namespace

Detection detectItems(const RgbdFrame& frame, const CellParameters& cell, const DetectorParameters& parameters) {
  const HeightMap map(frame, cell.table, parameters.cell);
  cv::Mat mask(map.rows(), map.columns(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.columns(); ++c) {
      const auto h = map.at(c, r);
      if (h && *h > parameters.min_height) mask.at<std::uint8_t>(r, c) = 255;
    }
  }
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<std::vector<cv::Point>> blobs(static_cast<std::size_t>(count));
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int l = labels.at<int>(r, c);
      if (l > 0) blobs[static_cast<std::size_t>(l)].emplace_back(c, r);
    }
  }
  Detection out;
  std::vector<Stack> stacks;
  const double cell_area = parameters.cell * parameters.cell;
  for (int l = 1; l < count; ++l) {
    const auto& blob = blobs[static_cast<std::size_t>(l)];
    if (static_cast<double>(blob.size()) * cell_area < parameters.min_area) continue;
    double top = 0.0;
    for (const cv::Point& p : blob) top = std::max(top, *map.at(p.x, p.y));
    const cv::RotatedRect box = cv::minAreaRect(blob);
    const double length = std::max(box.size.width, box.size.height) * parameters.cell;
    const double width = std::max(1e-9, static_cast<double>(std::min(box.size.width, box.size.height)) * parameters.cell);
    const Eigen::Vector2d box_centre = map.cellCentre(0, 0) + parameters.cell * Eigen::Vector2d(box.center.x, box.center.y);
    DetectedItem found;
    found.item.id = "det-" + std::to_string(out.items.size() + 1);
    if (top <= parameters.utensil_max_height && length / width >= parameters.utensil_min_aspect) {
      // The long axis of the box; angles are wrapped to the axis's [0, pi).
      const double angle = box.size.width >= box.size.height ? box.angle : box.angle + 90.0;
      found.item.kind = Kind::Utensil;
      found.item.variant = UtensilVariant::Fork;
      found.item.x = box_centre.x();
      found.item.y = box_centre.y();
      found.item.theta = wrapAxisAngle(angle * 3.14159265358979323846 / 180.0);
      found.confidence = std::clamp(1.0 - std::abs(length - cell.tableware.utensil.length) / cell.tableware.utensil.length, 0.0, 1.0);
    } else {
      std::vector<Eigen::Vector2d> lip;
      for (const cv::Point& p : blob) {
        if (*map.at(p.x, p.y) >= top - parameters.lip_band) lip.push_back(map.cellCentre(p.x, p.y));
      }
      Eigen::Vector2d centre;
      double radius = 0.0;
      const bool circle = fitCircle(lip, centre, radius);
      const double cup_error = std::abs(radius - cell.tableware.cup.rim_radius);
      const double bowl_error = std::abs(radius - cell.tableware.bowl.rim_radius);
      if (!circle || std::min(cup_error, bowl_error) > parameters.radius_tolerance) {
        out.unexplained.push_back("blob at " + at(box_centre) + ", " + formatFixed(top * 1000.0, 0) + " mm high, " +
                                  formatFixed(length, 3) + " x " + formatFixed(width, 3) + " m: no known kind" +
                                  (circle ? " (ring radius " + formatMetres(radius) + ")" : ""));
        continue;
      }
      found.item.kind = cup_error < bowl_error ? Kind::Cup : Kind::Bowl;
      found.item.x = centre.x();
      found.item.y = centre.y();
      found.confidence = std::clamp(1.0 - std::min(cup_error, bowl_error) / parameters.radius_tolerance, 0.0, 1.0);
    }
    stacks.push_back(Stack{{found.item}});
    out.items.push_back(std::move(found));
  }
  out.state = TableState(cell.table, std::move(stacks), cell.tableware);
  return out;
}

}  // namespace busboy
