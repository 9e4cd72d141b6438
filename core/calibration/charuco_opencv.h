// Internal to the calibration layer: the OpenCV board of a CharucoBoardSpec. Not for other
// layers, which stay free of OpenCV's headers.
#pragma once

#include <opencv2/aruco/charuco.hpp>

#include "calibration/charuco_board.h"

namespace busboy::calibration_detail {

// Throws std::invalid_argument for an unknown name.
cv::Ptr<cv::aruco::Dictionary> dictionaryByName(const std::string& name);
// Validates the spec (validateBoard) first.
cv::Ptr<cv::aruco::CharucoBoard> openCvBoard(const CharucoBoardSpec& spec);

}  // namespace busboy::calibration_detail
