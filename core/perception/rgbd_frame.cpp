#include "perception/rgbd_frame.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "model/scene_file.h"

namespace busboy {
namespace {

// The frames busboy reads are a camera's, well below this (the D455 gives 1280 x 800).
constexpr long long kMaxFramePixels = 4096LL * 4096LL;

// The width and height a PNG file's header (its IHDR chunk) declares, read before decoding so that
// a small file declaring a huge image is refused instead of decoded; nullopt for no PNG.
std::optional<std::pair<std::uint32_t, std::uint32_t>> pngSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> h{};
  if (!in.read(reinterpret_cast<char*>(h.data()), static_cast<std::streamsize>(h.size())))
    return std::nullopt;
  constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  constexpr std::array<unsigned char, 4> kIhdr{'I', 'H', 'D', 'R'};
  if (!std::equal(kSignature.begin(), kSignature.end(), h.begin()) ||
      !std::equal(kIhdr.begin(), kIhdr.end(), h.begin() + 12)) {
    return std::nullopt;
  }
  const auto be32 = [&h](std::size_t at) {
    return std::uint32_t{h[at]} << 24 | std::uint32_t{h[at + 1]} << 16 |
           std::uint32_t{h[at + 2]} << 8 | h[at + 3];
  };
  return std::pair{be32(16), be32(20)};
}

// camera.json's width or height: a whole number (get<int> of a larger one, which JSON holds as
// a double, would be undefined).
int wholePixels(const nlohmann::json& v, const char* field, const std::string& where) {
  if (!v.is_number_integer() || v.get<double>() < std::numeric_limits<int>::min() ||
      v.get<double>() > std::numeric_limits<int>::max()) {
    throw FrameError(where + "/camera.json: " + field + ": " + v.dump() +
                     " is not a whole number of pixels");
  }
  return v.get<int>();
}

}  // namespace

nlohmann::json cameraJson(const RgbdFrame& frame) {
  const CameraIntrinsics& k = frame.intrinsics;
  nlohmann::json cam{{"format", "busboy-camera"},
                     {"version", 1},
                     {"width", k.width},
                     {"height", k.height},
                     {"fx", k.fx},
                     {"fy", k.fy},
                     {"cx", k.cx},
                     {"cy", k.cy},
                     {"depth_unit", "mm"}};
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(frame.camera_to_table.matrix()(r, c));
    m.push_back(row);
  }
  cam["camera_to_table"] = m;
  return cam;
}

void writeFrame(const std::filesystem::path& dir, const RgbdFrame& frame, const TableState* truth,
                const TablewareDimensions& dims) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  if (frame.color.size() != 3 * pixels || frame.depth_mm.size() != pixels) {
    throw FrameError(dir.string() + ": the images do not match " + std::to_string(k.width) + " x " +
                     std::to_string(k.height));
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FrameError(dir.string() + ": cannot create the folder: " + ec.message());
  cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.color.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite((dir / "color.png").string(), bgr))
    throw FrameError((dir / "color.png").string() + ": cannot write");
  cv::Mat depth(k.height, k.width, CV_16UC1, const_cast<std::uint16_t*>(frame.depth_mm.data()));
  if (!cv::imwrite((dir / "depth.png").string(), depth))
    throw FrameError((dir / "depth.png").string() + ": cannot write");
  const nlohmann::json cam = cameraJson(frame);
  std::ofstream out(dir / "camera.json");
  out << cam.dump(2) << "\n";
  if (!out) throw FrameError((dir / "camera.json").string() + ": cannot write");
  if (truth) saveScene(dir / "scene.json", *truth, nlohmann::json::object(), dims);
}

void writeColourPng(const std::filesystem::path& file, int width, int height,
                    const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw FrameError(file.string() + ": the image does not match " + std::to_string(width) + " x " +
                     std::to_string(height));
  }
  cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(file.string(), bgr)) throw FrameError(file.string() + ": cannot write the PNG");
}

RgbdFrame readFrame(const std::filesystem::path& dir) {
  const std::string where = dir.string();
  RgbdFrame frame;
  std::ifstream in(dir / "camera.json");
  if (!in) throw FrameError(where + "/camera.json: cannot open");
  nlohmann::json cam;
  try {
    in >> cam;
  } catch (const nlohmann::json::exception& e) {
    throw FrameError(where + "/camera.json: malformed JSON: " + e.what());
  }
  try {
    CameraIntrinsics& k = frame.intrinsics;
    k.width = wholePixels(cam.at("width"), "width", where);
    k.height = wholePixels(cam.at("height"), "height", where);
    k.fx = cam.at("fx").get<double>();
    k.fy = cam.at("fy").get<double>();
    k.cx = cam.at("cx").get<double>();
    k.cy = cam.at("cy").get<double>();
    const auto& m = cam.at("camera_to_table");
    Eigen::Matrix4d t;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        t(r, c) = m.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
    frame.camera_to_table = Eigen::Isometry3d(t);
  } catch (const nlohmann::json::exception& e) {
    throw FrameError(where + "/camera.json: " + e.what());
  }
  const CameraIntrinsics& k = frame.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0.0) || !(k.fy > 0.0)) {
    throw FrameError(where + "/camera.json: width, height, fx and fy must be positive");
  }
  const std::string size = std::to_string(k.width) + " x " + std::to_string(k.height);
  if (static_cast<long long>(k.width) * k.height > kMaxFramePixels) {
    throw FrameError(where + "/camera.json: " + size +
                     " is more than the 4096 x 4096 pixels busboy reads");
  }
  // The images' headers first: decoding allocates what a header declares.
  for (const char* name : {"color.png", "depth.png"}) {
    const auto png = pngSize(dir / name);
    if (!png) throw FrameError(where + "/" + name + ": missing or unreadable (no PNG header)");
    if (png->first != static_cast<std::uint32_t>(k.width) ||
        png->second != static_cast<std::uint32_t>(k.height)) {
      throw FrameError(where + "/" + name + ": " + std::to_string(png->first) + " x " +
                       std::to_string(png->second) + " does not match camera.json's " + size);
    }
  }
  const cv::Mat bgr = cv::imread((dir / "color.png").string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw FrameError(where + "/color.png: missing or unreadable");
  const cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
  if (depth.empty()) throw FrameError(where + "/depth.png: missing or unreadable");
  if (depth.type() != CV_16UC1)
    throw FrameError(where + "/depth.png: expected 16-bit single-channel depth");
  for (const auto& [name, image] : {std::pair{"color.png", bgr}, std::pair{"depth.png", depth}}) {
    if (image.cols != k.width || image.rows != k.height) {
      throw FrameError(where + "/" + name + ": " + std::to_string(image.cols) + " x " +
                       std::to_string(image.rows) + " does not match camera.json's " +
                       std::to_string(k.width) + " x " + std::to_string(k.height));
    }
  }
  if (cv::countNonZero(depth) == 0) throw FrameError(where + "/depth.png: no depth reading at all");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  frame.color.assign(rgb.data, rgb.data + rgb.total() * 3);
  frame.depth_mm.resize(depth.total());
  for (int r = 0; r < depth.rows; ++r) {
    const auto* row = depth.ptr<std::uint16_t>(r);
    std::copy(row, row + depth.cols,
              frame.depth_mm.begin() + static_cast<std::ptrdiff_t>(r) * depth.cols);
  }
  return frame;
}

std::optional<TableState> readFrameTruth(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir / "scene.json")) return std::nullopt;
  return loadScene(dir / "scene.json").state;
}

}  // namespace busboy
