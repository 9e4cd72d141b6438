// busboy-detect: the table state perceived in one RGB-D frame folder (the twin's or a recorded
// camera's), printed in the scene file format, optionally with an annotated image.
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "model/scene_file.h"
#include "perception/item_detector.h"
#include "perception/rgbd_frame.h"

namespace {

using namespace busboy;

constexpr const char* kHelp =
    "Usage: busboy-detect FRAME_DIR [--json FILE] [--annotate FILE]\n"
    "\n"
    "Detects cups, bowls and utensils in a frame folder (color.png, depth.png, camera.json)\n"
    "and prints the table state in the scene file format.\n"
    "  --json FILE      write the scene file to FILE instead of standard output\n"
    "  --annotate FILE  write the colour image with the detections drawn (PNG)\n"
    "  -h, --help       this help\n"
    "Exit status: 0, 1 when the frame cannot be read, 2 for bad options.\n";

struct Options {
  std::string frame;
  std::optional<std::string> json;
  std::optional<std::string> annotate;
};

cv::Point pixel(const RgbdFrame& frame, double x, double y, double z) {
  const auto p = projectToPixel(frame.intrinsics, frame.camera_to_table, Eigen::Vector3d(x, y, z));
  return p ? cv::Point(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y()))) : cv::Point(-1, -1);
}

void annotate(const RgbdFrame& frame, const Detection& d, const std::string& file) {
  const CameraIntrinsics& k = frame.intrinsics;
  cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Mat image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  const CellParameters& cell = defaultCell();
  for (const DetectedItem& found : d.items) {
    const Item& it = found.item;
    const cv::Scalar colour = it.kind == Kind::Cup ? cv::Scalar(255, 200, 0) : it.kind == Kind::Bowl ? cv::Scalar(0, 200, 255) : cv::Scalar(80, 255, 80);
    if (isDish(it.kind)) {
      const DishDimensions& dish = dishDimensions(it.kind, cell.tableware);
      const cv::Point c = pixel(frame, it.x, it.y, dish.height);
      const cv::Point edge = pixel(frame, it.x + dish.rim_radius, it.y, dish.height);
      cv::circle(image, c, std::abs(edge.x - c.x), colour, 2);
      cv::drawMarker(image, c, colour, cv::MARKER_CROSS, 12, 2);
    } else {
      const Vec2 a = stableDirection(it.theta);
      const double h = 0.5 * cell.tableware.utensil.length;
      cv::line(image, pixel(frame, it.x - h * a.x, it.y - h * a.y, 0.015), pixel(frame, it.x + h * a.x, it.y + h * a.y, 0.015), colour, 2);
      cv::drawMarker(image, pixel(frame, it.x, it.y, 0.015), colour, cv::MARKER_DIAMOND, 10, 2);  // the grasp point
    }
    cv::putText(image, it.id, pixel(frame, it.x, it.y, 0.1) + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(file, image)) throw FrameError(file + ": cannot write the annotated image");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-h" || args[i] == "--help") {
      std::cout << kHelp;
      return 0;
    }
    if (args[i] == "--json" || args[i] == "--annotate") {
      if (i + 1 >= args.size()) {
        std::cerr << "busboy-detect: " << args[i] << " needs a value (see --help)\n";
        return 2;
      }
      const bool json = args[i] == "--json";
      const std::string value = args[++i];
      (json ? o.json : o.annotate) = value;
    } else if (args[i].rfind("-", 0) == 0 || !o.frame.empty()) {
      std::cerr << "busboy-detect: unknown argument '" << args[i] << "' (see --help)\n";
      return 2;
    } else {
      o.frame = args[i];
    }
  }
  if (o.frame.empty()) {
    std::cerr << "busboy-detect: a frame folder is required (see --help)\n";
    return 2;
  }
  try {
    const RgbdFrame frame = readFrame(o.frame);
    Detection d = detectItems(frame);
    // Ids by kind, as scene files have them.
    std::map<std::string, int> counts;
    std::vector<Stack> stacks;
    for (DetectedItem& found : d.items) {
      const std::string prefix(found.item.kind == Kind::Utensil ? toString(found.item.variant) : toString(found.item.kind));
      found.item.id = prefix + "-" + std::to_string(++counts[prefix]);
      stacks.push_back(Stack{{found.item}});
    }
    const TableState state(defaultCell().table, std::move(stacks));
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
