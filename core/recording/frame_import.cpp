#include "recording/frame_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <regex>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "recording/recording.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;

struct Named {
  fs::path file;
  std::optional<double> ms;  // the trailing number of the name, when there is one
};

// The files of one stream ("_Color" or "_Depth" in the name, .png), in the order of their names.
std::vector<Named> streamFiles(const fs::path& source, const std::string& stream) {
  const std::regex pattern(".*_" + stream + "(_([0-9]+(\\.[0-9]+)?))?\\.png", std::regex::icase);
  std::vector<Named> out;
  for (const auto& entry : fs::directory_iterator(source)) {
    if (!entry.is_regular_file()) continue;
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, pattern)) continue;
    Named n{entry.path(), std::nullopt};
    if (m[2].matched) n.ms = std::stod(m[2].str());
    out.push_back(std::move(n));
  }
  std::sort(out.begin(), out.end(), [](const Named& a, const Named& b) { return a.file < b.file; });
  return out;
}

double number(const nlohmann::json& j, const fs::path& file, const char* field) {
  if (!j.contains(field) || !j[field].is_number()) {
    throw RecordingError(file.string() + ": " + field + ": missing or not a number");
  }
  return j[field].get<double>();
}

}  // namespace

CameraIntrinsics readRealsenseIntrinsics(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw RecordingError(file.string() + ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw RecordingError(file.string() + ": not JSON: " + e.what());
  }
  CameraIntrinsics k;
  k.width = static_cast<int>(number(j, file, "width"));
  k.height = static_cast<int>(number(j, file, "height"));
  k.cx = number(j, file, "ppx");
  k.cy = number(j, file, "ppy");
  k.fx = number(j, file, "fx");
  k.fy = number(j, file, "fy");
  if (k.width < 16 || k.height < 16 || !(k.fx > 0.0) || !(k.fy > 0.0)) {
    throw RecordingError(file.string() + ": width, height, fx and fy must be positive (got " +
                         std::to_string(k.width) + "x" + std::to_string(k.height) + ", fx " +
                         std::to_string(k.fx) + ")");
  }
  return k;
}

FrameImportResult importFrames(const fs::path& source, const fs::path& out,
                               const FrameImportOptions& options) {
  if (!fs::is_directory(source)) throw RecordingError(source.string() + ": not a folder");
  if (!(options.depth_scale > 0.0)) throw RecordingError("the depth scale must be positive");
  if (!(options.fps > 0.0)) throw RecordingError("the frame rate must be positive");
  const CameraIntrinsics k = readRealsenseIntrinsics(options.intrinsics);
  const std::vector<Named> colour = streamFiles(source, "Color");
  const std::vector<Named> depth = streamFiles(source, "Depth");
  if (colour.empty() || depth.empty()) {
    throw RecordingError(source.string() + ": no pairs of *_Color*.png and *_Depth*.png files (" +
                         std::to_string(colour.size()) + " colour, " +
                         std::to_string(depth.size()) + " depth)");
  }
  FrameImportResult result;
  const std::size_t pairs = std::min(colour.size(), depth.size());
  if (colour.size() != depth.size()) {
    result.warnings.push_back(std::to_string(colour.size()) + " colour and " +
                              std::to_string(depth.size()) + " depth files: the last " +
                              std::to_string(std::max(colour.size(), depth.size()) - pairs) +
                              " have no partner and are left out");
  }
  RecordingWriter writer(out);
  const auto epoch = std::chrono::steady_clock::time_point{};
  const double first_ms = colour.front().ms.value_or(0.0);
  for (std::size_t i = 0; i < pairs; ++i) {
    const cv::Mat bgr = cv::imread(colour[i].file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw RecordingError(colour[i].file.string() + ": not an image");
    const cv::Mat d = cv::imread(depth[i].file.string(), cv::IMREAD_UNCHANGED);
    if (d.empty()) throw RecordingError(depth[i].file.string() + ": not an image");
    if (d.type() != CV_16UC1) {
      throw RecordingError(depth[i].file.string() +
                           ": depth must be a 16-bit single-channel PNG (a colourised " +
                           "depth image has lost its values)");
    }
    if (d.cols != bgr.cols || d.rows != bgr.rows) {
      throw RecordingError(depth[i].file.string() + ": depth " + std::to_string(d.cols) + "x" +
                           std::to_string(d.rows) + " is not aligned to the colour's " +
                           std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                           ": export it with depth aligned to colour");
    }
    if (bgr.cols != k.width || bgr.rows != k.height) {
      throw RecordingError(options.intrinsics.string() + ": intrinsics of " +
                           std::to_string(k.width) + "x" + std::to_string(k.height) + ", but " +
                           colour[i].file.filename().string() + " is " + std::to_string(bgr.cols) +
                           "x" + std::to_string(bgr.rows));
    }
    RgbdFrame f;
    f.intrinsics = k;
    f.camera_to_table = options.camera_to_table;
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    f.color.assign(rgb.datastart, rgb.dataend);
    f.depth_mm.resize(static_cast<std::size_t>(d.cols) * static_cast<std::size_t>(d.rows));
    const double to_mm = options.depth_scale * 1000.0;
    for (int r = 0; r < d.rows; ++r) {
      const std::uint16_t* row = d.ptr<std::uint16_t>(r);
      for (int c = 0; c < d.cols; ++c) {
        const double mm = std::round(row[c] * to_mm);
        f.depth_mm[static_cast<std::size_t>(r) * static_cast<std::size_t>(d.cols) +
                   static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(std::min(mm, 65535.0));
      }
    }
    const double t_ms =
        colour[i].ms ? *colour[i].ms - first_ms : 1000.0 * static_cast<double>(i) / options.fps;
    f.captured_at = epoch + std::chrono::microseconds(static_cast<std::int64_t>(t_ms * 1000.0) + 1);
    writer.add(f);
    ++result.frames;
  }
  return result;
}

}  // namespace busboy
