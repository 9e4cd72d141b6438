#include "recording/recording.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "perception/rgbd_frame.h"

namespace busboy {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIndexFile = "recording.json";

std::string folderName(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%06d", i);
  return name;
}

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
  throw RecordingError(file.string() + ": " + why);
}

}  // namespace

RecordingIndex readRecording(const fs::path& dir) {
  const fs::path file = dir / kIndexFile;
  std::ifstream in(file);
  if (!in) refuse(file, "cannot open (is " + dir.string() + " a recording?)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    refuse(file, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != "busboy-recording") {
    refuse(file, "format: not \"busboy-recording\"");
  }
  if (!j.contains("version") || !j["version"].is_number_integer())
    refuse(file, "version: missing or not a whole number");
  const int version = j["version"].get<int>();
  if (version < 1 || version > kRecordingVersion) {
    refuse(file, "version " + std::to_string(version) + ": this busboy reads version 1 to " +
                     std::to_string(kRecordingVersion));
  }
  if (!j.contains("frames") || !j["frames"].is_array())
    refuse(file, "frames: missing or not a list");
  RecordingIndex index;
  index.dir = dir;
  double last = -INFINITY;
  for (std::size_t i = 0; i < j["frames"].size(); ++i) {
    const nlohmann::json& e = j["frames"][i];
    const std::string where = "frames[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("folder") || !e["folder"].is_string())
      refuse(file, where + ".folder: missing");
    if (!e.contains("t") || !e["t"].is_number())
      refuse(file, where + ".t: missing or not a number");
    RecordingEntry entry{e["folder"].get<std::string>(), e["t"].get<double>()};
    const fs::path folder(entry.folder);
    if (folder.is_absolute() || folder.lexically_normal().string().rfind("..", 0) == 0) {
      refuse(file, where + ".folder: '" + entry.folder + "' is not inside the recording");
    }
    if (!fs::is_directory(dir / folder))
      refuse(file, where + ".folder: '" + entry.folder + "' is missing");
    if (!std::isfinite(entry.t) || entry.t < last) {
      refuse(file, where + ".t: " + std::to_string(entry.t) + " is before the frame ahead of it");
    }
    last = entry.t;
    index.frames.push_back(std::move(entry));
  }
  if (index.frames.empty())
    index.warnings.push_back(file.string() + ": the recording has no frames");
  return index;
}

RecordingWriter::RecordingWriter(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (fs::exists(dir_ / kIndexFile)) {
    throw RecordingError(dir_.string() + " already holds a recording; choose another folder");
  }
  if (fs::exists(dir_) && !fs::is_empty(dir_, ec)) {
    throw RecordingError(dir_.string() +
                         " is not empty; a recording goes into a new or empty folder");
  }
  fs::create_directories(dir_, ec);
  if (ec) throw RecordingError("cannot create " + dir_.string() + ": " + ec.message());
  writeIndex();
}

void RecordingWriter::add(const RgbdFrame& frame, const TableState* truth) {
  const auto at = frame.captured_at == std::chrono::steady_clock::time_point{}
                      ? std::chrono::steady_clock::now()
                      : frame.captured_at;
  if (!first_) first_ = at;
  const double t = std::max(index_.empty() ? 0.0 : index_.back().t,
                            std::chrono::duration<double>(at - *first_).count());
  const std::string name = folderName(frames());
  writeFrame(dir_ / name, frame, truth);
  index_.push_back({name, t});
  writeIndex();
}

void RecordingWriter::writeIndex() const {
  nlohmann::json frames = nlohmann::json::array();
  for (const RecordingEntry& e : index_) frames.push_back({{"folder", e.folder}, {"t", e.t}});
  const nlohmann::json j{
      {"format", "busboy-recording"}, {"version", kRecordingVersion}, {"frames", frames}};
  const fs::path file = dir_ / kIndexFile;
  const fs::path partial = dir_ / (std::string(kIndexFile) + ".partial");
  {
    std::ofstream out(partial);
    out << j.dump(1) << "\n";
    if (!out) throw RecordingError("cannot write " + partial.string());
  }
  std::error_code ec;
  fs::rename(partial, file, ec);
  if (ec) throw RecordingError("cannot write " + file.string() + ": " + ec.message());
}

}  // namespace busboy
