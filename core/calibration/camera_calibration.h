// Where the camera is, from one colour frame of the ChArUco board lying at a known pose on the
// table: the extrinsic calibration of the overhead D455. The intrinsics are the frame's own (the
// camera's factory calibration) and the image is taken to have no distortion, as RgbdFrame says.
//
// Units and frames: metres and radians; pixels in pixel-centre coordinates (the centre of the
// top-left pixel is (0, 0)), as CameraIntrinsics. camera_to_table is the optical frame (x right,
// y down, z forward) in the table frame, as RgbdFrame::camera_to_table.
#pragma once

#include <Eigen/Geometry>

#include "calibration/charuco_board.h"
#include "common/result.h"
#include "model/camera_frame.h"

namespace busboy {

struct CameraCalibrationOptions {
  int min_corners = 12;         // fewer chessboard corners found: refused
  double max_rms_px = 1.0;      // a larger RMS reprojection error: refused
  double corner_blur_px = 1.5;  // Gaussian sigma of the image the corners are refined on; 0: none
};

// An accepted calibration. Copyable value.
struct CameraCalibration {
  Eigen::Isometry3d camera_to_table = Eigen::Isometry3d::Identity();
  double rms_reprojection_px = 0.0;  // over the corners used, after the fit
  int corners_used = 0;              // chessboard corners found and fitted
  int markers_seen = 0;              // ArUco markers of the board detected
};

// Detects the board in `frame.color`, refines its chessboard corners to a fraction of a pixel
// and fits the pose (IPPE, then Levenberg-Marquardt on the reprojection error). Refuses, saying
// which and the figure: no marker of the board seen, fewer than options.min_corners corners, an
// RMS reprojection error above options.max_rms_px. `frame.camera_to_table` is not used.
// Throws std::invalid_argument for a frame whose colour does not match its intrinsics' size, or
// an invalid board (validateBoard).
Result<CameraCalibration> calibrateCamera(const RgbdFrame& frame, const CharucoBoardSpec& board,
                                          const CameraCalibrationOptions& options = {});

}  // namespace busboy
