// A recording: the frames a camera took during a run, in the frame-folder format
// (perception/rgbd_frame.h), with an index, so that any Camera can write one while a run goes on
// and a RecordedCamera (recorded_camera.h) plays it back.
//
//   DIR/recording.json  {"format": "busboy-recording", "version": 1,
//                        "frames": [{"folder": "frame-000000", "t": 0.0}, ...]}
//                       t: seconds since the first frame (steady clock), ascending
//   DIR/frame-NNNNNN/   one frame folder each; its camera.json carries the intrinsics and the
//                       camera's pose in the table frame (frames of one recording may differ)
//
// The index is rewritten after every frame (to a .partial file, then renamed), so a recording
// cut off by a crash holds every frame that was finished.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/camera_frame.h"
#include "model/table_state.h"

namespace busboy {

inline constexpr int kRecordingVersion = 1;

class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordingEntry {
  std::string folder;  // relative to the recording's folder
  double t = 0.0;      // s since the first frame
};

struct RecordingIndex {
  std::filesystem::path dir;
  std::vector<RecordingEntry> frames;
  std::vector<std::string> warnings;  // what was odd but usable
  std::filesystem::path folderOf(std::size_t i) const { return dir / frames.at(i).folder; }
};

// Reads and checks DIR/recording.json: the format and version, each entry's folder (present,
// inside DIR) and time (a number, not decreasing). Throws RecordingError naming the file, the
// entry and the field.
RecordingIndex readRecording(const std::filesystem::path& dir);

class RecordingWriter {
 public:
  // Creates `dir` (and its parents); refuses (RecordingError) a folder that already holds a
  // recording or anything else, so nothing is overwritten.
  explicit RecordingWriter(std::filesystem::path dir);
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  RecordingWriter(RecordingWriter&&) = delete;
  RecordingWriter& operator=(RecordingWriter&&) = delete;
  ~RecordingWriter() = default;

  // Writes the frame's folder and the index with it; `truth` (the twin's) as its scene.json.
  // Throws RecordingError (or FrameError) naming the file that could not be written.
  void add(const RgbdFrame& frame, const TableState* truth = nullptr);
  int frames() const { return static_cast<int>(index_.size()); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  void writeIndex() const;

  std::filesystem::path dir_;
  std::vector<RecordingEntry> index_;
  std::optional<std::chrono::steady_clock::time_point> first_;
};

}  // namespace busboy
