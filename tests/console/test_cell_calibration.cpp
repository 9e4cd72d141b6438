// The calibration dock's walk-through without a widget: the camera from a synthetic frame of the
// board (accepted) or a frame without it (refused, saying so), the base from touched points
// (accepted, or refused when a point was recorded wrong), the comparisons with the cell's
// values, and the cell file the results are saved into.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "cell_calibration.h"

namespace busboy {
namespace {

// The frame a distortion-free D455 at `camera_to_table` takes of `board` on a light grey table:
// each pixel the mean of 3 x 3 samples of the board's image where their rays meet its plane.
RgbdFrame syntheticFrame(const CharucoBoardSpec& board, const Eigen::Isometry3d& camera_to_table,
                         bool with_board = true) {
  const BoardImage image = renderCharucoBoard(board, 64 / board.square_length);
  const CameraIntrinsics k;
  const Eigen::Isometry3d camera_to_board = board.board_to_table.inverse() * camera_to_table;
  RgbdFrame frame;
  frame.intrinsics = k;
  frame.camera_to_table = camera_to_table;
  frame.color.resize(static_cast<std::size_t>(k.width) * k.height * 3);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      double sum = 0.0;
      for (int i = 0; i < 9; ++i) {
        const double du = (i % 3 - 1) / 3.0;
        const double dv = (i / 3 - 1) / 3.0;
        const Eigen::Vector3d ray =
            camera_to_board.linear() *
            Eigen::Vector3d((u + du - k.cx) / k.fx, (v + dv - k.cy) / k.fy, 1.0);
        const Eigen::Vector3d o = camera_to_board.translation();
        const Eigen::Vector3d p = o - ray * (o.z() / ray.z());  // on the board's plane z = 0
        const int c = static_cast<int>(std::floor(p.x() * image.pixels_per_metre));
        const int r = static_cast<int>(std::floor(p.y() * image.pixels_per_metre));
        const bool on = with_board && c >= 0 && r >= 0 && c < image.width && r < image.height;
        sum += on ? image.grey[static_cast<std::size_t>(r) * image.width + c] : 235.0;
      }
      const std::size_t at = 3 * (static_cast<std::size_t>(v) * k.width + u);
      frame.color[at] = frame.color[at + 1] = frame.color[at + 2] =
          static_cast<std::uint8_t>(std::lround(sum / 9.0));
    }
  }
  return frame;
}

Eigen::Isometry3d moved(const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset,
                        double yaw_rad) {
  Eigen::Isometry3d out = pose;
  out.translation() += offset;
  out.linear() =
      Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
  return out;
}

class CellCalibrationTest : public ::testing::Test {
 protected:
  CellCalibration calibration_{defaultCellFile(), CharucoBoardSpec{}};
  // Where the base really stands: 3 mm and 0.5 degrees from the cell file's.
  const Eigen::Isometry3d true_base_ =
      moved(defaultCellFile().base_in_table, {0.002, -0.002, 0.001}, 0.5 * M_PI / 180.0);

  Eigen::Vector3d touched(std::size_t i) const {
    return true_base_.inverse() * calibration_.points()[i].in_table;
  }
};

TEST_F(CellCalibrationTest, BeforeAnythingNothingIsAcceptedOrSaved) {
  EXPECT_EQ(calibration_.points().size(), 4u);
  EXPECT_EQ(calibration_.cameraStatus(), "Not taken yet");
  EXPECT_EQ(calibration_.cameraPose(), "");
  EXPECT_EQ(calibration_.baseStatus(), "Record at least 3 points (0 so far)");
  EXPECT_FALSE(calibration_.canSave());
  const Result<void> saved =
      calibration_.save(std::filesystem::temp_directory_path() / "busboy-never-written.json");
  EXPECT_FALSE(saved.ok());
  EXPECT_NE(saved.reason.find("nothing to save"), std::string::npos) << saved.reason;
  for (const PointRow& row : calibration_.pointRows()) EXPECT_EQ(row.status, "not recorded");
  EXPECT_NE(calibration_.pointRows()[0].label.find("Point 1: corner 0"), std::string::npos)
      << calibration_.pointRows()[0].label;
}

TEST_F(CellCalibrationTest, ABoardFrameFromAMovedCameraIsAcceptedAndSaysHowFarItMoved) {
  // 4 mm along x and 0.3 degrees about the vertical from where the cell file has it.
  const Eigen::Isometry3d truth =
      moved(defaultCellFile().camera_to_table, {0.004, 0.0, 0.0}, 0.3 * M_PI / 180.0);
  calibration_.setCameraResult(
      calibrateFromFrame(Result<RgbdFrame>::success(syntheticFrame(calibration_.board(), truth)),
                         calibration_.board()));
  ASSERT_TRUE(calibration_.cameraAccepted()) << calibration_.cameraStatus();
  EXPECT_EQ(calibration_.cameraStatus().rfind("Accepted: RMS ", 0), 0u)
      << calibration_.cameraStatus();
  EXPECT_NE(calibration_.cameraStatus().find("of 48 corners"), std::string::npos)
      << calibration_.cameraStatus();
  const PoseChange error = poseChange(truth, (**calibration_.camera()).camera_to_table);
  EXPECT_LT(error.distance_m, 0.001);
  EXPECT_LT(error.angle_rad * 180.0 / M_PI, 0.1);
  const PoseChange change = *calibration_.cameraChange();
  EXPECT_NEAR(change.distance_m, 0.004, 0.001);
  EXPECT_NEAR(change.angle_rad * 180.0 / M_PI, 0.3, 0.1);
  EXPECT_NE(calibration_.cameraPose().find("° off straight down; moved "), std::string::npos)
      << calibration_.cameraPose();
  EXPECT_EQ(calibration_.cameraPose().rfind("Camera at (", 0), 0u) << calibration_.cameraPose();
  EXPECT_EQ(calibration_.cameraPose().find("-0.0,"), std::string::npos)
      << calibration_.cameraPose();
  EXPECT_NE(calibration_.cameraPose().find(" from the cell's"), std::string::npos);
  EXPECT_TRUE(calibration_.canSave());
  EXPECT_NE(calibration_.saveSummary().find("Saves the camera (RMS "), std::string::npos)
      << calibration_.saveSummary();
  EXPECT_NE(calibration_.saveSummary().find("the base stays as it is"), std::string::npos)
      << calibration_.saveSummary();
}

TEST_F(CellCalibrationTest, AFrameWithoutTheBoardIsRefusedAsNotSeen) {
  const Eigen::Isometry3d pose = defaultCellFile().camera_to_table;
  calibration_.setCameraResult(calibrateFromFrame(
      Result<RgbdFrame>::success(syntheticFrame(calibration_.board(), pose, false)),
      calibration_.board()));
  EXPECT_FALSE(calibration_.cameraAccepted());
  EXPECT_EQ(calibration_.cameraStatus().rfind("Refused: ", 0), 0u) << calibration_.cameraStatus();
  EXPECT_NE(calibration_.cameraStatus().find("the board is not seen"), std::string::npos)
      << calibration_.cameraStatus();
  EXPECT_EQ(calibration_.cameraPose(), "");
  EXPECT_FALSE(calibration_.canSave());
}

TEST_F(CellCalibrationTest, AStationThatTakesNoFrameIsRefusedWithItsReason) {
  calibration_.setCameraResult(calibrateFromFrame(
      Result<RgbdFrame>::refused("this station cannot take a frame of the board"),
      calibration_.board()));
  EXPECT_EQ(calibration_.cameraStatus(),
            "Refused: no frame of the board: this station cannot take a frame of the board");
}

TEST_F(CellCalibrationTest, FourTouchedPointsFitTheBaseWithTheirResiduals) {
  calibration_.recordPoint(0, Result<Eigen::Vector3d>::success(touched(0)));
  calibration_.recordPoint(1, Result<Eigen::Vector3d>::success(touched(1)));
  EXPECT_EQ(calibration_.baseStatus(), "Record at least 3 points (2 so far)");
  EXPECT_FALSE(calibration_.baseAccepted());
  calibration_.recordPoint(2, Result<Eigen::Vector3d>::success(touched(2)));
  ASSERT_TRUE(calibration_.baseAccepted()) << calibration_.baseStatus();
  EXPECT_NE(calibration_.baseStatus().find("over 3 points"), std::string::npos)
      << calibration_.baseStatus();
  calibration_.recordPoint(3, Result<Eigen::Vector3d>::success(touched(3)));
  ASSERT_TRUE(calibration_.baseAccepted()) << calibration_.baseStatus();
  EXPECT_EQ(calibration_.baseStatus().rfind("Accepted: RMS 0.00 mm, worst 0.00 mm (point ", 0), 0u)
      << calibration_.baseStatus();
  EXPECT_NE(calibration_.baseStatus().find("over 4 points"), std::string::npos)
      << calibration_.baseStatus();
  const PoseChange error = poseChange(true_base_, (**calibration_.fit()).base_to_table);
  EXPECT_LT(error.distance_m, 1e-6);
  EXPECT_LT(error.angle_rad, 1e-6);
  const PoseChange change = *calibration_.baseChange();
  EXPECT_NEAR(change.distance_m, std::sqrt(0.002 * 0.002 * 2 + 0.001 * 0.001), 1e-6);
  EXPECT_NEAR(change.angle_rad * 180.0 / M_PI, 0.5, 1e-6);
  EXPECT_NE(calibration_.basePose().find("yaw 0.50°; moved 3.0 mm and 0.50° from the cell's"),
            std::string::npos)
      << calibration_.basePose();
  for (const PointRow& row : calibration_.pointRows()) {
    EXPECT_TRUE(row.recorded);
    EXPECT_NE(row.status.find("in the base frame, residual 0.00 mm"), std::string::npos)
        << row.status;
  }
}

TEST_F(CellCalibrationTest, APointRecordedWrongIsRefusedNamingIt) {
  for (std::size_t i = 0; i < 4; ++i) {
    // Point 3 touched 10 mm beside its mark.
    const Eigen::Vector3d error =
        i == 2 ? Eigen::Vector3d(0.010, 0.0, 0.0) : Eigen::Vector3d::Zero();
    calibration_.recordPoint(i, Result<Eigen::Vector3d>::success(touched(i) + error));
  }
  EXPECT_FALSE(calibration_.baseAccepted());
  const std::string status = calibration_.baseStatus();
  EXPECT_EQ(status.rfind("Refused: robot-table fit: pair ", 0), 0u) << status;
  EXPECT_NE(status.find("more than 0.0020 m"), std::string::npos) << status;
  EXPECT_NE(status.find("pair 2 is point 3"), std::string::npos) << status;
  EXPECT_EQ(calibration_.basePose(), "");
  // Touched again, right this time: accepted.
  calibration_.recordPoint(2, Result<Eigen::Vector3d>::success(touched(2)));
  EXPECT_TRUE(calibration_.baseAccepted()) << calibration_.baseStatus();
}

TEST_F(CellCalibrationTest, APointTheStationCannotReadIsListedAndLeftOutOfTheFit) {
  calibration_.recordPoint(0,
                           Result<Eigen::Vector3d>::refused("not available on this station yet"));
  for (std::size_t i = 1; i < 4; ++i)
    calibration_.recordPoint(i, Result<Eigen::Vector3d>::success(touched(i)));
  EXPECT_EQ(calibration_.pointRows()[0].status, "not recorded: not available on this station yet");
  EXPECT_EQ(calibration_.recordedCount(), 3u);
  EXPECT_TRUE(calibration_.baseAccepted()) << calibration_.baseStatus();
  EXPECT_THROW(calibration_.recordPoint(4, Result<Eigen::Vector3d>::success(touched(0))),
               std::out_of_range);
  calibration_.clearPoints();
  EXPECT_EQ(calibration_.recordedCount(), 0u);
  EXPECT_FALSE(calibration_.fit().has_value());
}

TEST_F(CellCalibrationTest, TheResultsAreSavedIntoTheCellFile) {
  const Eigen::Isometry3d truth = moved(defaultCellFile().camera_to_table, {0.0, 0.003, 0.0}, 0.0);
  calibration_.setCameraResult(
      calibrateFromFrame(Result<RgbdFrame>::success(syntheticFrame(calibration_.board(), truth)),
                         calibration_.board()));
  for (std::size_t i = 0; i < 4; ++i)
    calibration_.recordPoint(i, Result<Eigen::Vector3d>::success(touched(i)));
  ASSERT_TRUE(calibration_.cameraAccepted() && calibration_.baseAccepted());
  EXPECT_NE(calibration_.saveSummary().find("Saves the camera (RMS "), std::string::npos);
  EXPECT_NE(calibration_.saveSummary().find(" and the base (RMS 0.00 mm)"), std::string::npos)
      << calibration_.saveSummary();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "busboy-test-calibrated-cell.json";
  const Result<void> saved = calibration_.save(path);
  ASSERT_TRUE(saved.ok()) << saved.reason;
  const CellFile back = readCellFile(path);
  std::filesystem::remove(path);
  EXPECT_LT(poseChange(back.camera_to_table, (**calibration_.camera()).camera_to_table).distance_m,
            1e-6);
  EXPECT_LT(poseChange(back.base_in_table, true_base_).distance_m, 1e-6);
  ASSERT_TRUE(back.camera_reprojection_error_px.has_value());
  EXPECT_NEAR(*back.camera_reprojection_error_px, (**calibration_.camera()).rms_reprojection_px,
              1e-6);
  ASSERT_TRUE(back.base_fit_residual_m.has_value());
  EXPECT_NEAR(*back.base_fit_residual_m, (**calibration_.fit()).rms_residual_m, 1e-9);
  EXPECT_NEAR(back.cell.robot_base.y, true_base_.translation().y(), 1e-9);
  // A folder that does not exist: refused, saying why.
  const Result<void> nowhere = calibration_.save("/nonexistent-busboy-folder/cell.json");
  EXPECT_FALSE(nowhere.ok());
  EXPECT_FALSE(nowhere.reason.empty());
}

}  // namespace
}  // namespace busboy
