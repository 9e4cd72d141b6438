// Where the robot stands on the table: the rigid transform from the robot's base frame to the
// table frame, fitted by least squares (Kabsch / Umeyama without scale) to points touched with
// the tool centre point. Each pair is the TCP position the arm reports (forward kinematics of its
// joint readings, in the base frame) while the TCP rests on a point whose table position is
// known: a marked point of the calibration board, a scribed mark.
//
// Units and frames: metres. base frame: the robot's base link as its controller reports TCP
// positions; table frame: model/cell_parameters.h (z up from the table top).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "calibration/charuco_board.h"
#include "common/result.h"

namespace busboy {

struct PointPair {
  Eigen::Vector3d in_base = Eigen::Vector3d::Zero();   // m, TCP position reported by the arm
  Eigen::Vector3d in_table = Eigen::Vector3d::Zero();  // m, the same point's known table position
};

struct RobotTableFitOptions {
  double max_residual_m = 0.002;  // any pair further off after the fit: refused
  // Points closer than this (RMS distance) to one line leave the rotation about it undetermined:
  // refused as collinear.
  double min_spread_m = 0.01;
};

// An accepted fit. Copyable value.
struct RobotTableFit {
  Eigen::Isometry3d base_to_table =
      Eigen::Isometry3d::Identity();  // the base frame in the table frame
  double rms_residual_m = 0.0;
  double worst_residual_m = 0.0;
  std::size_t worst_index = 0;      // the pair with the worst residual
  std::vector<double> residuals_m;  // |base_to_table * in_base - in_table| of each pair
};

// Refuses, saying which and the figure: fewer than 3 pairs; points (of either frame) collinear
// or coincident within options.min_spread_m; a pair off by more than options.max_residual_m
// after the fit (naming the pair). Throws std::invalid_argument for a coordinate that is not
// finite, naming the pair.
Result<RobotTableFit> fitRobotToTable(const std::vector<PointPair>& pairs,
                                      const RobotTableFitOptions& options = {});

// A point of the board to touch with the TCP. Copyable value.
struct MarkedPoint {
  std::string name;   // e.g. "corner 0 (top-left of the board's image)", for the operator
  int corner_id = 0;  // its chessboard corner (charuco_board.h)
  Eigen::Vector3d in_table = Eigen::Vector3d::Zero();  // m
};

// The inner corners of the board's four corner squares, the chessboard corners furthest apart,
// in the table frame: the board's top-left, top-right, bottom-left and bottom-right in its
// image. Their spread (0.455 x 0.325 m on the default board) keeps the fit's rotation well
// determined. Throws what validateBoard throws.
std::vector<MarkedPoint> boardMarkedPoints(const CharucoBoardSpec& board);

}  // namespace busboy
