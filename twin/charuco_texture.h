// The calibration board in the twin: the ChArUco board's image (calibration/charuco_board.h) on a
// quad lying where the board spec says, so the simulated D455 sees what the real one sees when
// the board is put on the table, and the camera can be calibrated from it.
#pragma once

#include <osg/Node>
#include <osg/ref_ptr>

#include "calibration/charuco_board.h"

namespace busboy {

// How far above the table top (m) the board's quad is drawn: enough for the depth buffer to keep
// it in front of the table at the camera's distance (no z-fighting), and less than a printed
// board's thickness.
inline constexpr double kBoardLift = 0.0005;

// A quad covering the board exactly, its image drawn unlit (pure black and white whatever the
// light) and mipmapped. The image's top-left corner at the board frame's origin, columns along
// +x and rows along +y (charuco_board.h); lifted kBoardLift along the table's z above
// board.board_to_table. pixels_per_square sets the texture's resolution; a power of two keeps
// every mipmap level aligned with the squares. For CellScene::setTableDecal. Throws what
// renderCharucoBoard throws.
osg::ref_ptr<osg::Node> makeCharucoBoardNode(const CharucoBoardSpec& board,
                                             int pixels_per_square = 256);

}  // namespace busboy
