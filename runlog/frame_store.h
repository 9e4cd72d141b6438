// Writes the frame each decision was made on (colour and depth PNG, camera.json: the frame folder
// format of perception/rgbd_frame.h) beside the run database, on a thread of its own: encoding a
// 1280 x 720 frame's PNGs takes tens of milliseconds that a run must not wait for.
//
// Layout: <database stem>.frames/run-<id>/frame-<seq>/. A folder is written under a temporary
// name and renamed into place, so a crash leaves a whole frame or none. Folders are named
// relative to the database's folder, so a database moved with its frames still finds them.
//
// Threading: store(), takeWritten() and flush() are safe from any thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "model/camera_frame.h"

namespace busboy {

class FrameStore {
 public:
  struct Written {
    std::int64_t run = 0;
    int seq = 0;
    std::int64_t bytes = 0;  // on disk; 0 when it could not be written
    std::string error;       // why not, when it could not
  };

  explicit FrameStore(const std::filesystem::path& database);
  FrameStore(const FrameStore&) = delete;
  FrameStore& operator=(const FrameStore&) = delete;
  FrameStore(FrameStore&&) = delete;
  FrameStore& operator=(FrameStore&&) = delete;
  ~FrameStore();  // writes what is queued, then stops

  // Queues the frame; returns its folder relative to the database's folder.
  std::string store(std::int64_t run, int seq, std::shared_ptr<const RgbdFrame> frame);
  // The writes finished since the last call.
  std::vector<Written> takeWritten();
  // Waits until everything queued is on disk.
  void flush();

  // The frame folder named `folder` of the database at `database`.
  static std::filesystem::path locate(const std::filesystem::path& database,
                                      const std::string& folder);
  // Removes run `run`'s frames from disk (deleting a run from the history).
  static void removeRun(const std::filesystem::path& database, std::int64_t run);

 private:
  struct Job {
    std::int64_t run = 0;
    int seq = 0;
    std::filesystem::path folder;
    std::shared_ptr<const RgbdFrame> frame;
  };
  void loop();

  std::filesystem::path database_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  std::vector<Written> written_;
  bool busy_ = false;
  bool stopping_ = false;
  std::thread thread_;  // last: started when everything above exists
};

}  // namespace busboy
