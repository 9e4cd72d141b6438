#include "cell_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/format.h"

namespace busboy {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// formatFixed without the "-0.0" of a value that rounds to zero.
std::string fixed(double value, int decimals) {
  const std::string text = formatFixed(value, decimals);
  return text.find_first_not_of("-0.") == std::string::npos && text[0] == '-' ? text.substr(1)
                                                                              : text;
}

std::string millimetres(const Eigen::Vector3d& v) {
  return "(" + fixed(1000.0 * v.x(), 1) + ", " + fixed(1000.0 * v.y(), 1) + ", " +
         fixed(1000.0 * v.z(), 1) + ") mm";
}

std::string mm(double metres, int decimals = 2) { return fixed(1000.0 * metres, decimals) + " mm"; }

std::string degrees(double radians) { return fixed(radians * kDegPerRad, 2) + "°"; }

}  // namespace

PoseChange poseChange(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  return {(to.translation() - from.translation()).norm(),
          Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle()};
}

std::string describeChange(const PoseChange& change) {
  return mm(change.distance_m, 1) + " and " + degrees(change.angle_rad);
}

Result<CameraCalibration> calibrateFromFrame(const Result<RgbdFrame>& frame,
                                             const CharucoBoardSpec& board,
                                             const CameraCalibrationOptions& options) {
  if (!frame) return Result<CameraCalibration>::refused("no frame of the board: " + frame.reason);
  try {
    return calibrateCamera(*frame, board, options);
  } catch (const std::invalid_argument& e) {
    return Result<CameraCalibration>::refused(std::string("the frame cannot be calibrated from: ") +
                                              e.what());
  }
}

CellCalibration::CellCalibration(CellFile current, CharucoBoardSpec board,
                                 CameraCalibrationOptions camera, RobotTableFitOptions fit)
    : current_(std::move(current)),
      board_(std::move(board)),
      camera_options_(camera),
      fit_options_(fit),
      points_(boardMarkedPoints(board_)),
      touched_(points_.size()) {}

void CellCalibration::setCameraResult(Result<CameraCalibration> result) {
  camera_ = std::move(result);
}

std::string CellCalibration::cameraStatus() const {
  if (!camera_) return "Not taken yet";
  if (!camera_->ok()) return "Refused: " + camera_->reason;
  const CameraCalibration& c = **camera_;
  return "Accepted: RMS " + formatFixed(c.rms_reprojection_px, 3) + " px over " +
         std::to_string(c.corners_used) + " of " + std::to_string(board_.cornerCount()) +
         " corners (" + std::to_string(c.markers_seen) + " markers)";
}

std::optional<PoseChange> CellCalibration::cameraChange() const {
  if (!cameraAccepted()) return std::nullopt;
  return poseChange(current_.camera_to_table, (**camera_).camera_to_table);
}

std::string CellCalibration::cameraPose() const {
  if (!cameraAccepted()) return "";
  const Eigen::Isometry3d& pose = (**camera_).camera_to_table;
  // The optical axis against straight down.
  const double tilt = std::acos(std::clamp(-pose.linear().col(2).z(), -1.0, 1.0));
  return "Camera at " + millimetres(pose.translation()) + ", " + degrees(tilt) +
         " off straight down; moved " + describeChange(*cameraChange()) + " from the cell's";
}

void CellCalibration::recordPoint(std::size_t index, Result<Eigen::Vector3d> tcp_in_base) {
  if (index >= points_.size()) {
    throw std::out_of_range("marked point " + std::to_string(index + 1) + ": the board has " +
                            std::to_string(points_.size()) + " marked points");
  }
  touched_[index] = std::move(tcp_in_base);
  refit();
}

void CellCalibration::clearPoints() {
  for (auto& t : touched_) t.reset();
  refit();
}

std::size_t CellCalibration::recordedCount() const {
  return static_cast<std::size_t>(
      std::count_if(touched_.begin(), touched_.end(), [](const auto& t) { return t && t->ok(); }));
}

void CellCalibration::refit() {
  std::vector<PointPair> pairs;
  fitted_.clear();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (touched_[i] && touched_[i]->ok()) {
      pairs.push_back({**touched_[i], points_[i].in_table});
      fitted_.push_back(i);
    }
  }
  if (pairs.size() < 3) {
    fit_.reset();
    return;
  }
  fit_ = fitRobotToTable(pairs, fit_options_);
}

std::vector<PointRow> CellCalibration::pointRows() const {
  std::vector<PointRow> rows;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    PointRow row;
    row.label = "Point " + std::to_string(i + 1) + ": " + points_[i].name + ", at " +
                millimetres(points_[i].in_table) + " on the table";
    const auto& t = touched_[i];
    if (!t) {
      row.status = "not recorded";
    } else if (!t->ok()) {
      row.status = "not recorded: " + t->reason;
      row.refused = true;
    } else {
      row.recorded = true;
      row.status = "TCP " + millimetres(**t) + " in the base frame";
      if (baseAccepted()) {
        const auto at = std::find(fitted_.begin(), fitted_.end(), i);
        row.status += ", residual " +
                      mm((**fit_).residuals_m[static_cast<std::size_t>(at - fitted_.begin())]);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string CellCalibration::baseStatus() const {
  if (!fit_) return "Record at least 3 points (" + std::to_string(recordedCount()) + " so far)";
  if (!fit_->ok()) {
    // The fit names its pairs by index; say which points they are.
    std::string which;
    for (std::size_t k = 0; k < fitted_.size(); ++k) {
      which += (k ? ", " : "") + std::string("pair ") + std::to_string(k) + " is point " +
               std::to_string(fitted_[k] + 1);
    }
    return "Refused: " + fit_->reason + " (" + which + ")";
  }
  const RobotTableFit& f = **fit_;
  return "Accepted: RMS " + mm(f.rms_residual_m) + ", worst " + mm(f.worst_residual_m) +
         " (point " + std::to_string(fitted_[f.worst_index] + 1) + ") over " +
         std::to_string(fitted_.size()) + " points";
}

std::optional<PoseChange> CellCalibration::baseChange() const {
  if (!baseAccepted()) return std::nullopt;
  return poseChange(current_.base_in_table, (**fit_).base_to_table);
}

std::string CellCalibration::basePose() const {
  if (!baseAccepted()) return "";
  const Eigen::Isometry3d& pose = (**fit_).base_to_table;
  const double yaw = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
  return "Base at " + millimetres(pose.translation()) + ", yaw " + degrees(yaw) + "; moved " +
         describeChange(*baseChange()) + " from the cell's";
}

Result<CellFile> CellCalibration::calibratedCell() const {
  if (!canSave())
    return Result<CellFile>::refused(
        "nothing to save: neither the camera nor the base is accepted");
  CellFile file = current_;
  if (cameraAccepted()) {
    file.camera_to_table = (**camera_).camera_to_table;
    file.camera_reprojection_error_px = (**camera_).rms_reprojection_px;
    file.cell.camera_height = file.camera_to_table.translation().z();
  }
  if (baseAccepted()) {
    file.base_in_table = (**fit_).base_to_table;
    file.base_fit_residual_m = (**fit_).rms_residual_m;
    file.cell.robot_base = {file.base_in_table.translation().x(),
                            file.base_in_table.translation().y()};
  }
  return Result<CellFile>::success(std::move(file));
}

std::string CellCalibration::saveSummary() const {
  if (!canSave()) return "Nothing to save yet: accept the camera or the base first";
  std::string s = "Saves ";
  if (cameraAccepted())
    s += "the camera (RMS " + fixed((**camera_).rms_reprojection_px, 3) + " px)";
  if (cameraAccepted() && baseAccepted()) s += " and ";
  if (baseAccepted()) s += "the base (RMS " + mm((**fit_).rms_residual_m) + ")";
  if (!cameraAccepted()) s += "; the camera stays as it is";
  if (!baseAccepted()) s += "; the base stays as it is";
  return s;
}

Result<void> CellCalibration::save(const std::filesystem::path& path) const {
  const Result<CellFile> file = calibratedCell();
  if (!file) return Result<void>::refused(file.reason);
  try {
    writeCellFile(path, *file);
  } catch (const CellFileError& e) {
    return Result<void>::refused(e.what());
  }
  return Result<void>::success();
}

}  // namespace busboy
