// busboy-detect: the table state perceived in one RGB-D frame folder (the twin's or a recorded
// camera's), printed in the scene file format, optionally with an annotated image.
#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera_overlay.h"
#include "cli/build_info.h"
#include "cli/cell_option.h"
#include "detect/detect_options.h"
#include "model/scene_file.h"
#include "perception/item_detector.h"
#include "perception/rgbd_frame.h"

namespace {

using namespace busboy;

cv::Point toCv(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

cv::Scalar colourOf(OverlayRole role) {  // BGR
  switch (role) {
    case OverlayRole::Cup: return cv::Scalar(255, 200, 0);
    case OverlayRole::Bowl: return cv::Scalar(0, 200, 255);
    case OverlayRole::Utensil: return cv::Scalar(80, 255, 80);
    case OverlayRole::GraspPoint:
    case OverlayRole::Unexplained: return cv::Scalar(0, 0, 255);
    case OverlayRole::Offered: return cv::Scalar(255, 0, 255);
  }
  return cv::Scalar(255, 255, 255);
}

// The console's camera overlay (console/camera_overlay.h), drawn with OpenCV, and every
// unexplained blob's description at the top.
void annotate(const RgbdFrame& frame, const Detection& d, const CellParameters& cell,
              const std::string& file) {
  const CameraIntrinsics& k = frame.intrinsics;
  cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Mat image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  const CameraOverlay overlay = cameraOverlay(frame, d, nullptr, nullptr, cell.tableware);
  for (const OverlayShape& s : overlay.shapes) {
    const cv::Scalar colour = colourOf(s.role);
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : s.points) points.push_back(toCv(p));
    const int r = static_cast<int>(std::lround(s.radius));
    switch (s.type) {
      case OverlayShape::Type::Circle:
        cv::circle(image, points[0], r, colour, 2, cv::LINE_AA);
        break;
      case OverlayShape::Type::Polygon:
        cv::polylines(image, points, true, colour, 1, cv::LINE_AA);
        break;
      case OverlayShape::Type::Line:
        cv::line(image, points[0], points[1], colour, 1, cv::LINE_AA);
        break;
      case OverlayShape::Type::Arrow:
        cv::arrowedLine(image, points[0], points[1], colour, 2, cv::LINE_AA);
        break;
      case OverlayShape::Type::Cross:
        cv::drawMarker(image, points[0], colour, cv::MARKER_CROSS, 2 * r, 2);
        break;
      case OverlayShape::Type::Diamond:
        cv::drawMarker(image, points[0], colour, cv::MARKER_DIAMOND, 2 * r, 2);
        break;
      case OverlayShape::Type::Label:
        cv::putText(image, s.text, points[0], cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                    cv::LINE_AA);
        break;
    }
  }
  for (std::size_t i = 0; i < d.unexplained.size(); ++i) {
    cv::putText(image, "unexplained: " + d.unexplained[i].description,
                cv::Point(10, 24 + 20 * static_cast<int>(i)), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  }
  if (!cv::imwrite(file, image)) throw FrameError(file + ": cannot write the annotated image");
}

}  // namespace

int main(int argc, char** argv) {
  const DetectParse parsed = parseDetectOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed.error.empty()) {
    std::cerr << "busboy-detect: " << parsed.error << "\n";
    return 2;
  }
  if (parsed.options.help) {
    std::cout << detectHelpText();
    return 0;
  }
  if (parsed.options.version) {
    std::cout << cli::versionText("busboy-detect");
    return 0;
  }
  const DetectOptions& o = parsed.options;
  try {
    const cli::ToolCell tool = cli::loadToolCell(o.cell_file);
    const CellParameters& cell = tool.file.cell;
    const RgbdFrame frame = readFrame(o.frame);
    Detection d = detectItems(frame, cell);
    nameByKind(d);
    const TableState& state = d.state;
    for (const UnexplainedBlob& u : d.unexplained)
      std::cerr << "busboy-detect: unexplained: " << u.description << "\n";
    if (o.json) {
      saveScene(*o.json, state, nlohmann::json::object(), cell.tableware);
    } else {
      std::cout << serializeScene(state, nlohmann::json::object(), cell.tableware);
    }
    if (o.annotate) annotate(frame, d, cell, *o.annotate);
  } catch (const std::exception& e) {
    std::cerr << "busboy-detect: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
