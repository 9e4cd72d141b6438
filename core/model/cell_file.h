// Cell files: the one JSON description of a physical cell that every busboy tool reads with
// --cell. It holds what differs from one cell to the next: the camera (intrinsics, pose and how
// well it was calibrated), where the robot base stands, which arm it is, and the cell's sizes
// (table, bin, gripper, tableware). docs/cell-file.md documents every field; in short:
//
//   {"format": "busboy-cell", "version": 2,
//    "camera": {"intrinsics": {"width": 1280, "height": 720, "fx": 645.7, "fy": 644.8, "cx": 643.0,
//    "cy": 361.0},
//               "camera_to_table": {"translation": [0, 0, 0.83], "rotation": [[1, 0, 0], [0, -1,
//               0], [0, 0, -1]]}},
//    "robot": {"arm": "ur5", "base_in_table": {"translation": [0, -0.42, 0], "rotation": [[1, 0,
//    0], ...]}}, "table": {...}, "bin": {...}, "gripper": {...}, "tableware": {...}}
//
// Units: metres, radians, pixels for the intrinsics. Frames: the table frame (origin at the centre
// of the table top, z up, see vec.h); the camera's optical frame is x right, y down, z forward.
// Reading validates everything and throws CellFileError with a message naming the file, the JSON
// field path and the value, e.g. "cell.json: camera.intrinsics.fx: -3 must be positive".
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "model/camera_frame.h"
#include "model/cell_parameters.h"

namespace busboy {

class CellFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::string_view kCellFormat = "busboy-cell";
// Version 1: one cup, one bowl; version 2: the catalogue lists several and their nesting.
inline constexpr int kCellVersion = 2;

struct CellFile {
  // Sizes of the cell. Kept consistent with the poses below: cell.camera_height is
  // camera_to_table's z, cell.robot_base is base_in_table's x and y, cell.tcp_offset the robot's.
  CellParameters cell{};
  CameraIntrinsics intrinsics{};
  // The camera's optical frame in the table frame (metres).
  Eigen::Isometry3d camera_to_table = Eigen::Isometry3d::Identity();
  // The robot's base frame (the UR base_link) in the table frame (metres).
  Eigen::Isometry3d base_in_table = Eigen::Isometry3d::Identity();
  std::string arm = "ur5";  // "ur5" or "ur5e"
  // From a calibration, when the camera or the base was calibrated; absent otherwise.
  std::optional<double> camera_reprojection_error_px;  // RMS reprojection error, pixels
  std::optional<double> base_fit_residual_m;           // RMS residual of the base's fit, metres
};

// The design's cell: defaultCell(), CameraIntrinsics{}, overheadCameraPose(), a UR5 whose base
// stands at (robot_base.x, robot_base.y, 0), unrotated; no calibration figures.
CellFile defaultCellFile();

// `source` names the text in messages (a file path, "<stdin>", ...). Throws CellFileError.
CellFile parseCellFile(std::string_view text, std::string_view source);
CellFile readCellFile(const std::filesystem::path& path);

// Checks a cell as readCellFile does, `source` naming it in the message; throws CellFileError.
void validateCellFile(const CellFile& file, std::string_view source);

nlohmann::json cellFileToJson(const CellFile& file);
// Validates, then writes atomically (a temporary file renamed over the target); throws
// CellFileError on an invalid cell or a failure to write.
void writeCellFile(const std::filesystem::path& path, const CellFile& file);

}  // namespace busboy
