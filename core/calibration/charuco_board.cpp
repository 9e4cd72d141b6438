#include "calibration/charuco_board.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

#include "calibration/charuco_opencv.h"
#include "common/check.h"
#include "common/format.h"

namespace busboy {
namespace {

using Named = std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME>;
// Names as OpenCV spells them, so a spec reads like the board's printout.
constexpr std::array kDictionaries{
    Named{"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    Named{"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    Named{"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    Named{"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    Named{"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    Named{"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    Named{"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    Named{"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    Named{"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    Named{"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    Named{"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    Named{"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    Named{"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    Named{"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    Named{"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    Named{"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    Named{"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
};

[[noreturn]] void badField(const std::string& field, const std::string& value,
                           const std::string& why) {
  throw std::invalid_argument("ChArUco board: " + field + " = " + value + ": " + why);
}

}  // namespace

namespace calibration_detail {

cv::Ptr<cv::aruco::Dictionary> dictionaryByName(const std::string& name) {
  for (const auto& [known, id] : kDictionaries) {
    if (name == known) return cv::aruco::getPredefinedDictionary(id);
  }
  badField("dictionary", "'" + name + "'",
           "not an OpenCV predefined dictionary (e.g. DICT_5X5_100)");
}

cv::Ptr<cv::aruco::CharucoBoard> openCvBoard(const CharucoBoardSpec& spec) {
  validateBoard(spec);
  return cv::aruco::CharucoBoard::create(
      spec.squares_x, spec.squares_y, static_cast<float>(spec.square_length),
      static_cast<float>(spec.marker_length), dictionaryByName(spec.dictionary));
}

}  // namespace calibration_detail

Eigen::Isometry3d boardCentredOnTable(double width, double height) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  // The board's origin is its image's top-left corner: -x and, the image's top being away from
  // the robot, +y.
  pose.translation() = Eigen::Vector3d(-0.5 * width, 0.5 * height, 0.0);
  return pose;
}

void validateBoard(const CharucoBoardSpec& spec) {
  if (spec.squares_x < 2)
    badField("squares_x", std::to_string(spec.squares_x), "at least 2 squares a side");
  if (spec.squares_y < 2)
    badField("squares_y", std::to_string(spec.squares_y), "at least 2 squares a side");
  if (!(spec.square_length > 0.0) || !std::isfinite(spec.square_length)) {
    badField("square_length", formatFixed(spec.square_length, 4) + " m", "must be positive");
  }
  if (!(spec.marker_length > 0.0) || !(spec.marker_length < spec.square_length)) {
    badField("marker_length", formatFixed(spec.marker_length, 4) + " m",
             "must be positive and smaller than square_length " +
                 formatFixed(spec.square_length, 4) + " m");
  }
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      calibration_detail::dictionaryByName(spec.dictionary);
  const int white_squares = spec.squares_x * spec.squares_y / 2;
  if (dictionary->bytesList.rows < white_squares) {
    badField("dictionary", "'" + spec.dictionary + "'",
             "has " + std::to_string(dictionary->bytesList.rows) + " markers, the board's " +
                 std::to_string(white_squares) + " white squares need more");
  }
}

Eigen::Vector3d cornerInBoard(const CharucoBoardSpec& spec, int id) {
  if (id < 0 || id >= spec.cornerCount()) {
    throw std::invalid_argument("ChArUco board: corner id " + std::to_string(id) + " outside [0, " +
                                std::to_string(spec.cornerCount()) + ")");
  }
  const int per_row = spec.squares_x - 1;
  return Eigen::Vector3d((id % per_row + 1) * spec.square_length,
                         (id / per_row + 1) * spec.square_length, 0.0);
}

Eigen::Vector3d cornerInTable(const CharucoBoardSpec& spec, int id) {
  return spec.board_to_table * cornerInBoard(spec, id);
}

BoardImage renderCharucoBoard(const CharucoBoardSpec& spec, double pixels_per_metre) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = calibration_detail::openCvBoard(spec);
  const double per_square = std::round(pixels_per_metre * spec.square_length);
  if (!(per_square >= 20.0) || !std::isfinite(per_square)) {
    throw std::invalid_argument("ChArUco board image: " + formatFixed(pixels_per_metre, 1) +
                                " pixels per metre gives " + formatFixed(per_square, 0) +
                                " pixels per square, at least 20 are needed");
  }
  const int square_px = static_cast<int>(per_square);
  BoardImage image;
  image.width = spec.squares_x * square_px;
  image.height = spec.squares_y * square_px;
  image.pixels_per_metre = per_square / spec.square_length;
  cv::Mat drawn;
  // OpenCV draws the black squares at whole multiples of the square's size in pixels, the image
  // spanning the board exactly when there is no margin.
  board->draw(cv::Size(image.width, image.height), drawn, 0, 1);
  BUSBOY_CHECK(drawn.type() == CV_8UC1 && drawn.cols == image.width && drawn.rows == image.height,
               "OpenCV drew the board " + std::to_string(drawn.cols) + " x " +
                   std::to_string(drawn.rows) + " of type " + std::to_string(drawn.type()) +
                   ", asked for " + std::to_string(image.width) + " x " +
                   std::to_string(image.height) + " grey");
  image.grey.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int r = 0; r < image.height; ++r) {
    const std::uint8_t* row = drawn.ptr<std::uint8_t>(r);
    std::copy(row, row + image.width,
              image.grey.begin() + static_cast<std::ptrdiff_t>(r) * image.width);
  }
  return image;
}

}  // namespace busboy
