#include "calibration/robot_table_fit.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>

#include "common/format.h"

namespace busboy {
namespace {

constexpr const char* kFitWhat = "robot-table fit: ";

// RMS distance of the points from their best-fitting line.
double spreadOffLine(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd centred(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    centred.row(static_cast<Eigen::Index>(i)) = (points[i] - mean).transpose();
  // The singular values beyond the first measure the spread across the principal line.
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  return std::sqrt((s(1) * s(1) + s(2) * s(2)) / static_cast<double>(points.size()));
}

std::string collinearMessage(const char* frame, std::size_t n, double spread, double limit) {
  return std::string(kFitWhat) + "the " + std::to_string(n) + " points in the " + frame +
         " frame are collinear or coincident (RMS distance " + formatFixed(spread, 4) +
         " m from their common line, at least " + formatFixed(limit, 4) +
         " m is needed): touch a point off that line";
}

}  // namespace

Result<RobotTableFit> fitRobotToTable(const std::vector<PointPair>& pairs,
                                      const RobotTableFitOptions& options) {
  if (pairs.size() < 3) {
    return Result<RobotTableFit>::refused(std::string(kFitWhat) + std::to_string(pairs.size()) +
                                          " point pairs, at least 3 not on one line are needed");
  }
  std::vector<Eigen::Vector3d> base;
  std::vector<Eigen::Vector3d> table;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!pairs[i].in_base.allFinite() || !pairs[i].in_table.allFinite()) {
      throw std::invalid_argument(std::string(kFitWhat) + "pair " + std::to_string(i) +
                                  " has a coordinate that is not finite");
    }
    base.push_back(pairs[i].in_base);
    table.push_back(pairs[i].in_table);
  }
  if (const double s = spreadOffLine(table); s < options.min_spread_m) {
    return Result<RobotTableFit>::refused(
        collinearMessage("table", pairs.size(), s, options.min_spread_m));
  }
  if (const double s = spreadOffLine(base); s < options.min_spread_m) {
    return Result<RobotTableFit>::refused(
        collinearMessage("robot base", pairs.size(), s, options.min_spread_m));
  }

  // Kabsch: the rotation that best maps the centred base points onto the centred table points.
  const double n = static_cast<double>(pairs.size());
  Eigen::Vector3d base_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d table_mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < pairs.size(); ++i) base_mean += base[i], table_mean += table[i];
  base_mean /= n;
  table_mean /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < pairs.size(); ++i)
    covariance += (base[i] - base_mean) * (table[i] - table_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  // A reflection fits coplanar or noisy points as well; the base is a right-handed frame.
  fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  RobotTableFit fit;
  fit.base_to_table.linear() = svd.matrixV() * fix * svd.matrixU().transpose();
  fit.base_to_table.translation() = table_mean - fit.base_to_table.linear() * base_mean;

  double sum_squares = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double r = (fit.base_to_table * base[i] - table[i]).norm();
    fit.residuals_m.push_back(r);
    sum_squares += r * r;
    if (r > fit.worst_residual_m) fit.worst_residual_m = r, fit.worst_index = i;
  }
  fit.rms_residual_m = std::sqrt(sum_squares / n);
  if (!(fit.worst_residual_m <= options.max_residual_m)) {
    const PointPair& worst = pairs[fit.worst_index];
    return Result<RobotTableFit>::refused(
        std::string(kFitWhat) + "pair " + std::to_string(fit.worst_index) + " (table " +
        formatPoint(worst.in_table.x(), worst.in_table.y(), worst.in_table.z()) + ") is off by " +
        formatFixed(fit.worst_residual_m, 4) + " m after the fit, more than " +
        formatFixed(options.max_residual_m, 4) + " m (RMS " + formatFixed(fit.rms_residual_m, 4) +
        " m over " + std::to_string(pairs.size()) + " pairs)");
  }
  return Result<RobotTableFit>::success(std::move(fit));
}

std::vector<MarkedPoint> boardMarkedPoints(const CharucoBoardSpec& board) {
  validateBoard(board);
  const int per_row = board.squares_x - 1;
  const int last = board.cornerCount() - 1;
  const std::vector<std::pair<const char*, int>> corners{{"top-left", 0},
                                                         {"top-right", per_row - 1},
                                                         {"bottom-left", last - per_row + 1},
                                                         {"bottom-right", last}};
  std::vector<MarkedPoint> points;
  for (const auto& [where, id] : corners) {
    points.push_back(
        MarkedPoint{"corner " + std::to_string(id) + " (" + where + " of the board's image)", id,
                    cornerInTable(board, id)});
  }
  return points;
}

}  // namespace busboy
