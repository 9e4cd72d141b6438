// The ChArUco board the cell is calibrated with: a chessboard whose white squares hold ArUco
// markers, lying on the table. Its corners are found to a fraction of a pixel (the chessboard),
// and each is identified by the markers around it, so a partly hidden board still calibrates.
//
// Units: metres. Frames:
// - board frame (OpenCV's for a ChArUco board): origin at the board's outer corner that is the
//   top-left corner of its image (renderCharucoBoard); x along the squares_x side, which is the
//   image's columns, to the right; y along the squares_y side, the image's rows, downwards; z into
//   the board, away from its printed face (x cross y). The chessboard corner `id` (0 to
//   (squares_x - 1) * (squares_y - 1) - 1, row by row from the origin) is at
//   ((id % (squares_x - 1) + 1) * square_length, (id / (squares_x - 1) + 1) * square_length, 0).
// - table frame: as everywhere in busboy (model/cell_parameters.h), z up from the table top.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace busboy {

// The board frame of a board of width x height metres lying face up in the middle of the table,
// its x along the table's x: its image reads upright to the overhead camera (optical y along the
// table's -y), so board y runs along the table's -y and board z along -z.
Eigen::Isometry3d boardCentredOnTable(double width, double height);

// A fixed description of the board and where it lies. Copyable value.
struct CharucoBoardSpec {
  // 9 x 7 squares of 0.065 m: on the twin's noiseless frames from a camera a few degrees off
  // overhead, 7 x 5 squares of 0.07 m left 1.3 mm and 0.09 degrees of error, this 0.3 mm and
  // 0.02 degrees (twice the corners, spread wider, pin the camera's tilt).
  int squares_x = 9;
  int squares_y = 7;
  double square_length = 0.065;  // m, a chessboard square's side
  double marker_length = 0.048;  // m, an ArUco marker's side, inside a white square
  // An OpenCV predefined dictionary by its name: DICT_4X4_50 ... DICT_7X7_1000,
  // DICT_ARUCO_ORIGINAL.
  std::string dictionary = "DICT_5X5_100";
  // The board frame in the table frame; a real board's face is its thickness above the table.
  // The default 0.585 x 0.455 board leaves 0.0975 m of white table on each side along x and
  // 0.0775 m along y.
  Eigen::Isometry3d board_to_table = boardCentredOnTable(9 * 0.065, 7 * 0.065);

  double width() const { return squares_x * square_length; }   // m, along board x
  double height() const { return squares_y * square_length; }  // m, along board y
  int cornerCount() const { return (squares_x - 1) * (squares_y - 1); }
};

// Throws std::invalid_argument naming the field and its value: fewer than 2 squares a side, a
// length not positive, a marker not smaller than its square, an unknown dictionary, or one with
// fewer markers than the board's white squares.
void validateBoard(const CharucoBoardSpec& spec);

// A chessboard corner by its id, in the board frame and in the table frame (see the top of this
// file). Throws std::invalid_argument for an id outside [0, cornerCount()).
Eigen::Vector3d cornerInBoard(const CharucoBoardSpec& spec, int id);
Eigen::Vector3d cornerInTable(const CharucoBoardSpec& spec, int id);

// The board's printed face as an image, to print or to texture the twin's board with.
// Copyable value.
struct BoardImage {
  int width = 0;   // pixels, along board x
  int height = 0;  // pixels, along board y
  // width * height grey levels, row 0 at the top; 0 black, 255 white.
  std::vector<std::uint8_t> grey;
  // Pixel (column c, row r) covers board x in [c, c + 1] / pixels_per_metre and y in
  // [r, r + 1] / pixels_per_metre: the image's top-left corner is the board's origin, its
  // columns run along +x, its rows along +y, and it covers the board exactly (no margin).
  double pixels_per_metre = 0.0;
};

// The board at about `pixels_per_metre`: rounded to a whole number of pixels per square, so that
// every square, whose corners are what calibration measures, ends on a pixel edge. Throws
// std::invalid_argument for an invalid spec or fewer than 20 pixels per square (markers would
// not be drawn legibly).
BoardImage renderCharucoBoard(const CharucoBoardSpec& spec, double pixels_per_metre);

}  // namespace busboy
