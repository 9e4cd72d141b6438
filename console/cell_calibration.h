// The calibration dock's walk-through, Qt-free: where the camera is (step 1: the ChArUco board
// laid on the table, one frame, calibration/camera_calibration.h) and where the robot's base
// stands (step 2: the tool centre point touched to each of the board's marked points, the fit of
// calibration/robot_table_fit.h), each accepted or refused with the reason, compared with the
// cell's current values, and the accepted results put into a copy of the cell file to save.
// The widget (widgets/calibration_dock.h) shows the texts worked out here and forwards clicks.
//
// Units: metres and radians inside; the texts say mm, degrees and pixels. Frames: the table
// frame (model/cell_parameters.h); the TCP positions recorded are in the robot's base frame.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "calibration/camera_calibration.h"
#include "calibration/robot_table_fit.h"
#include "common/result.h"
#include "model/cell_file.h"

namespace busboy {

// How far a pose moved: the distance between the origins and the angle of the relative rotation.
struct PoseChange {
  double distance_m = 0.0;
  double angle_rad = 0.0;
};
PoseChange poseChange(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to);
// "0.3 mm and 0.02°"
std::string describeChange(const PoseChange& change);

// Step 1's work, done off the GUI thread: the camera's calibration from the station's frame of
// the board, or the station's refusal to take one (its reason kept).
Result<CameraCalibration> calibrateFromFrame(const Result<RgbdFrame>& frame,
                                             const CharucoBoardSpec& board,
                                             const CameraCalibrationOptions& options = {});

// One marked point of step 2 as the dock lists it.
struct PointRow {
  std::string label;   // "Point 1: corner 0 (top-left of the board's image)"
  std::string status;  // "not recorded", "TCP (x, y, z) mm in the base frame, residual 0.02 mm",
                       // "refused: ..."
  bool recorded = false;
  bool refused = false;  // the station could not read the TCP there
};

class CellCalibration {
 public:
  // `current` is the cell as it stands (what results are compared with and saved into);
  // `board` lies where its board_to_table says, printed face included. Throws what
  // boardMarkedPoints throws for an invalid board.
  CellCalibration(CellFile current, CharucoBoardSpec board, CameraCalibrationOptions camera = {},
                  RobotTableFitOptions fit = {});
  CellCalibration(const CellCalibration&) = default;
  CellCalibration& operator=(const CellCalibration&) = default;
  CellCalibration(CellCalibration&&) = default;
  CellCalibration& operator=(CellCalibration&&) = default;
  ~CellCalibration() = default;

  const CellFile& current() const { return current_; }
  const CharucoBoardSpec& board() const { return board_; }
  const CameraCalibrationOptions& cameraOptions() const { return camera_options_; }
  const std::vector<MarkedPoint>& points() const { return points_; }

  // Step 1: the result of the board's frame (calibrateFromFrame), replacing the one before.
  void setCameraResult(Result<CameraCalibration> result);
  bool cameraAccepted() const { return camera_ && camera_->ok(); }
  const std::optional<Result<CameraCalibration>>& camera() const { return camera_; }
  // "Not taken yet", "Accepted: RMS 0.118 px over 48 corners (31 markers)", "Refused: <reason>".
  std::string cameraStatus() const;
  // The accepted pose and how far it is from the cell's: "Camera at (0.0, 0.0, 830.0) mm, 0.00° off
  // straight down; moved 0.3 mm and 0.02° from the cell's"; "" when not accepted.
  std::string cameraPose() const;
  std::optional<PoseChange> cameraChange() const;

  // Step 2: the TCP in the base frame with the tool on point `index`, or why it could not be
  // read; replaces that point's earlier record and fits again once 3 or more are recorded.
  // Throws std::out_of_range for an index not below points().size().
  void recordPoint(std::size_t index, Result<Eigen::Vector3d> tcp_in_base);
  void clearPoints();
  std::size_t recordedCount() const;
  std::vector<PointRow> pointRows() const;
  bool baseAccepted() const { return fit_ && fit_->ok(); }
  const std::optional<Result<RobotTableFit>>& fit() const { return fit_; }
  // "Record at least 3 points (1 so far)", "Accepted: RMS 0.01 mm, worst 0.02 mm (point 3) over
  // 4 points", "Refused: <reason>".
  std::string baseStatus() const;
  // As cameraPose(), for the base: "Base at (0.0, -420.0, 0.0) mm, yaw 0.00°; moved ...".
  std::string basePose() const;
  std::optional<PoseChange> baseChange() const;

  // The results to save: the current cell with each accepted pose and its figure (the camera's
  // RMS reprojection error, the base's RMS residual); refused when nothing is accepted.
  bool canSave() const { return cameraAccepted() || baseAccepted(); }
  Result<CellFile> calibratedCell() const;
  // "Saves the camera (RMS 0.118 px) and the base (RMS 0.01 mm)" or why there is nothing.
  std::string saveSummary() const;
  // Writes calibratedCell() to `path` (writeCellFile); refused with the reason when there is
  // nothing to save or the file cannot be written.
  Result<void> save(const std::filesystem::path& path) const;

 private:
  void refit();

  CellFile current_;
  CharucoBoardSpec board_;
  CameraCalibrationOptions camera_options_;
  RobotTableFitOptions fit_options_;
  std::vector<MarkedPoint> points_;
  std::optional<Result<CameraCalibration>> camera_;
  std::vector<std::optional<Result<Eigen::Vector3d>>> touched_;  // per point
  std::vector<std::size_t> fitted_;  // the points of the fit, in its pairs' order
  std::optional<Result<RobotTableFit>> fit_;
};

}  // namespace busboy
