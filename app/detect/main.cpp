// busboy-detect: the table state perceived in one RGB-D frame folder (the twin's or a recorded
// camera's), printed in the scene file format, optionally with an annotated image.
#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detect/detect_options.h"
#include "model/scene_file.h"
#include "model/stack_geometry.h"
#include "perception/item_detector.h"
#include "perception/rgbd_frame.h"

namespace {

using namespace busboy;

cv::Point pixel(const RgbdFrame& frame, double x, double y, double z) {
  const auto p = projectToPixel(frame.intrinsics, frame.camera_to_table, Eigen::Vector3d(x, y, z));
  return p ? cv::Point(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y()))) : cv::Point(-1, -1);
}

// Circles at the rims, boxes around utensils with their axes and grasp points, ids with their
// confidence, and every unexplained blob's description at the top.
void annotate(const RgbdFrame& frame, const Detection& d, const std::string& file) {
  const CameraIntrinsics& k = frame.intrinsics;
  cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Mat image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  const TablewareDimensions& dims = defaultCell().tableware;
  for (const Stack& stack : d.state.stacks()) {
    const std::vector<double> lips = lipHeights(stack, dims);
    for (std::size_t level = 0; level < stack.items.size(); ++level) {
      const Item& it = stack.items[level];
      const auto found = std::find_if(d.items.begin(), d.items.end(), [&](const DetectedItem& f) { return f.item.id == it.id; });
      const double confidence = found != d.items.end() ? found->confidence : 0.0;
      const double z = lips[level];
      const cv::Scalar colour = it.kind == Kind::Cup ? cv::Scalar(255, 200, 0) : it.kind == Kind::Bowl ? cv::Scalar(0, 200, 255) : cv::Scalar(80, 255, 80);
      cv::Point label_at;
      if (isDish(it.kind)) {
        const double r = found != d.items.end() && found->radius > 0.0 ? found->radius : dishDimensions(it.kind, dims).rim_radius;
        const cv::Point c = pixel(frame, it.x, it.y, z);
        cv::circle(image, c, std::abs(pixel(frame, it.x + r, it.y, z).x - c.x), colour, 2, cv::LINE_AA);
        cv::drawMarker(image, c, colour, cv::MARKER_CROSS, 12, 2);
        label_at = pixel(frame, it.x - 0.6 * r, it.y + 0.6 * r - 0.012 * static_cast<double>(level), z);
      } else {
        const Vec2 a = stableDirection(it.theta);
        const Vec2 n{-a.y, a.x};
        const double h = 0.5 * dims.utensil.length;
        const double w = 0.5 * dims.utensil.width;
        std::vector<cv::Point> box;
        for (const auto& [sa, sn] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
          box.push_back(pixel(frame, it.x + sa * h * a.x + sn * w * n.x, it.y + sa * h * a.y + sn * w * n.y, z));
        }
        cv::polylines(image, box, true, colour, 1, cv::LINE_AA);
        cv::line(image, pixel(frame, it.x - h * a.x, it.y - h * a.y, z), pixel(frame, it.x + h * a.x, it.y + h * a.y, z), colour, 1, cv::LINE_AA);
        if (found != d.items.end() && found->grasp_point) {
          const Eigen::Vector3d& g = *found->grasp_point;
          cv::drawMarker(image, pixel(frame, g.x(), g.y(), g.z()), cv::Scalar(0, 0, 255), cv::MARKER_DIAMOND, 10, 2);
        }
        label_at = pixel(frame, it.x + 0.02 * n.x, it.y + 0.02 * n.y, z);
      }
      cv::putText(image, it.id + " " + std::to_string(static_cast<int>(std::lround(100.0 * confidence))) + "%", label_at,
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    }
  }
  for (std::size_t i = 0; i < d.unexplained.size(); ++i) {
    cv::putText(image, "unexplained: " + d.unexplained[i], cv::Point(10, 24 + 20 * static_cast<int>(i)), cv::FONT_HERSHEY_SIMPLEX, 0.5,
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
  const DetectOptions& o = parsed.options;
  try {
    const RgbdFrame frame = readFrame(o.frame);
    Detection d = detectItems(frame);
    nameByKind(d);
    const TableState& state = d.state;
    for (const std::string& u : d.unexplained) std::cerr << "busboy-detect: unexplained: " << u << "\n";
    if (o.json) {
      saveScene(*o.json, state);
    } else {
      std::cout << serializeScene(state);
    }
    if (o.annotate) annotate(frame, d, *o.annotate);
  } catch (const std::exception& e) {
    std::cerr << "busboy-detect: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
