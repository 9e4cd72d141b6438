// What the Camera view draws over a frame, worked out without Qt: the detected tableware (rims,
// utensil boxes and axes, grasp points, ids with kind and confidence), the unexplained blobs, and
// the action on offer (jaws at each grasp point, the pull's arrow, the stack's target), all in
// the frame's pixel coordinates (pixel-centre convention, row 0 at the top). The widget paints
// these shapes and hit-tests the items for its hover text; busboy-detect draws the same shapes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/camera_frame.h"
#include "perception/item_detector.h"
#include "planning/action.h"

namespace busboy {

// What a shape shows, which picks its colour.
enum class OverlayRole { Cup, Bowl, Utensil, GraspPoint, Unexplained, Offered };

struct OverlayShape {
  enum class Type { Circle, Polygon, Line, Arrow, Cross, Diamond, Label };
  Type type = Type::Line;
  OverlayRole role = OverlayRole::Offered;
  std::vector<Eigen::Vector2d>
      points;           // Circle, Cross, Diamond, Label: the centre (or anchor) first
  double radius = 0.0;  // Circle: px; Cross, Diamond: half size, px
  std::string text;     // Label
};

// A detected item as the hover text describes it, with where it is in the image.
struct OverlayItem {
  std::string id;
  std::string kind;          // "cup", "bowl", "fork", "spoon"
  Eigen::Vector3d position;  // table frame, m: the footprint's centre at its rim's height
  double confidence = 0.0;   // 0..1
  Eigen::Vector2d pixel;     // where it is in the image
  double pick_radius = 0.0;  // px: the hover hits within this distance
};

struct CameraOverlay {
  std::vector<OverlayShape> shapes;
  std::vector<OverlayItem> items;
};

// The detections of `detection` (items named as in `tracked`, where given: the ids the run
// decides with) and the action on offer, for a frame with these intrinsics and pose.
CameraOverlay cameraOverlay(const RgbdFrame& frame, const Detection& detection,
                            const TableState* tracked, const Action* offered,
                            const TablewareDimensions& dims);

// The item under `pixel` (the nearest whose pick radius holds it), or null.
const OverlayItem* itemAt(const CameraOverlay& overlay, const Eigen::Vector2d& pixel);

// "cup-2 (cup) at (0.112, -0.034, 0.092) m, confidence 97%".
std::string describe(const OverlayItem& item);

}  // namespace busboy
