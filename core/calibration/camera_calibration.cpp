#include "calibration/camera_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/charuco_opencv.h"
#include "common/format.h"

namespace busboy {
namespace {

constexpr const char* kWhat = "ChArUco camera calibration: ";

cv::Mat greyOf(const RgbdFrame& frame) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::size_t expected = static_cast<std::size_t>(std::max(k.width, 0)) *
                               static_cast<std::size_t>(std::max(k.height, 0)) * 3;
  if (k.width <= 0 || k.height <= 0 || frame.color.size() != expected) {
    throw std::invalid_argument(std::string(kWhat) + "the frame's colour has " +
                                std::to_string(frame.color.size()) + " bytes, its intrinsics' " +
                                std::to_string(k.width) + " x " + std::to_string(k.height) +
                                " RGB image needs " + std::to_string(expected));
  }
  // OpenCV only reads the frame's bytes here.
  const cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

// Half the side of the corner refinement's search window. The window must stay within the white
// gap between a chessboard corner and the markers around it, whose edges would pull the corner
// off: 80 % of that gap as it appears, judged from the detected markers' sides.
int refinementHalfWindow(const std::vector<std::vector<cv::Point2f>>& markers,
                         const CharucoBoardSpec& spec) {
  std::vector<double> sides;
  for (const auto& m : markers) {
    for (std::size_t i = 0; i < m.size(); ++i)
      sides.push_back(cv::norm(m[i] - m[(i + 1) % m.size()]));
  }
  std::nth_element(sides.begin(), sides.begin() + static_cast<std::ptrdiff_t>(sides.size() / 2),
                   sides.end());
  const double marker_px = sides[sides.size() / 2];
  const double gap_px =
      0.5 * marker_px * (spec.square_length - spec.marker_length) / spec.marker_length;
  return std::clamp(static_cast<int>(0.8 * gap_px), 2, 10);
}

}  // namespace

Result<CameraCalibration> calibrateCamera(const RgbdFrame& frame, const CharucoBoardSpec& spec,
                                          const CameraCalibrationOptions& options) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = calibration_detail::openCvBoard(spec);
  const cv::Mat grey = greyOf(frame);
  const CameraIntrinsics& k = frame.intrinsics;

  std::vector<std::vector<cv::Point2f>> found_corners;
  std::vector<int> found_ids;
  cv::aruco::detectMarkers(grey, board->dictionary, found_corners, found_ids);
  // Markers of the dictionary that are not on this board (another board, a stray print) are not
  // evidence of it.
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  for (std::size_t i = 0; i < found_ids.size(); ++i) {
    if (std::find(board->ids.begin(), board->ids.end(), found_ids[i]) == board->ids.end()) continue;
    marker_corners.push_back(found_corners[i]);
    marker_ids.push_back(found_ids[i]);
  }
  const std::string frame_size = std::to_string(k.width) + " x " + std::to_string(k.height);
  if (marker_ids.empty()) {
    return Result<CameraCalibration>::refused(
        std::string(kWhat) + "the board is not seen: no marker of its " +
        std::to_string(board->ids.size()) + " (" + spec.dictionary + ") in the " + frame_size +
        " frame");
  }

  const cv::Matx33d camera_matrix(k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board, corners, ids,
                                       camera_matrix, cv::noArray());
  const int needed = std::max(options.min_corners, 4);  // the pose needs 4 points at the least
  if (static_cast<int>(corners.size()) < needed) {
    return Result<CameraCalibration>::refused(
        std::string(kWhat) + "too few chessboard corners: " + std::to_string(corners.size()) +
        " found (from " + std::to_string(marker_ids.size()) + " markers), at least " +
        std::to_string(needed) + " are needed");
  }
  // Refined again: OpenCV 4.6's interpolation hands back corners about half a pixel down and to
  // the right of where they are (measured on synthetic images); a plain sub-pixel search from
  // there finds them to a few hundredths of a pixel.
  // On a slightly blurred copy: the saddle's gradients then spread over more pixels than the one or
  // two of a sharp edge, and the search no longer follows how the edges fall on the pixel grid
  // (on synthetic frames, a third of the error of the sharp image).
  cv::Mat smooth = grey;
  if (options.corner_blur_px > 0.0)
    cv::GaussianBlur(grey, smooth, cv::Size(0, 0), options.corner_blur_px);
  const int half = refinementHalfWindow(marker_corners, spec);
  cv::cornerSubPix(smooth, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));

  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d p = cornerInBoard(spec, ids[i]);
    object.emplace_back(p.x(), p.y(), p.z());
    image.emplace_back(corners[i].x, corners[i].y);
  }
  cv::Mat rvec;
  cv::Mat tvec;
  if (!cv::solvePnP(object, image, camera_matrix, cv::noArray(), rvec, tvec, false,
                    cv::SOLVEPNP_IPPE)) {
    return Result<CameraCalibration>::refused(std::string(kWhat) + "no pose fits the " +
                                              std::to_string(ids.size()) + " corners found");
  }
  cv::solvePnPRefineLM(object, image, camera_matrix, cv::noArray(), rvec, tvec);

  std::vector<cv::Point2d> reprojected;
  cv::projectPoints(object, rvec, tvec, camera_matrix, cv::noArray(), reprojected);
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2d d = reprojected[i] - image[i];
    sum_squares += d.dot(d);
  }
  const double rms = std::sqrt(sum_squares / static_cast<double>(image.size()));
  if (!(rms <= options.max_rms_px)) {
    return Result<CameraCalibration>::refused(std::string(kWhat) + "RMS reprojection error " +
                                              formatFixed(rms, 3) + " px over " +
                                              std::to_string(ids.size()) + " corners exceeds " +
                                              formatFixed(options.max_rms_px, 3) + " px");
  }

  cv::Matx33d rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  cv::cv2eigen(rotation, r);
  Eigen::Isometry3d board_to_camera = Eigen::Isometry3d::Identity();
  board_to_camera.linear() = r;
  board_to_camera.translation() =
      Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  if (!(board_to_camera.translation().z() > 0.0)) {
    return Result<CameraCalibration>::refused(
        std::string(kWhat) + "the fitted board lies behind the camera (z " +
        formatMetres(board_to_camera.translation().z()) + ")");
  }

  CameraCalibration out;
  out.camera_to_table = spec.board_to_table * board_to_camera.inverse();
  out.rms_reprojection_px = rms;
  out.corners_used = static_cast<int>(ids.size());
  out.markers_seen = static_cast<int>(marker_ids.size());
  return Result<CameraCalibration>::success(out);
}

}  // namespace busboy
