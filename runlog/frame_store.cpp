#include "frame_store.h"

#include <cstdio>

#include "perception/rgbd_frame.h"
#include "run_log.h"

namespace busboy {
namespace {

std::string runFolder(std::int64_t run) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06lld", static_cast<long long>(run));
  return name;
}

std::string frameFolder(std::int64_t run, int seq) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame-%03d", seq);
  return runFolder(run) + name;
}

std::int64_t folderBytes(const std::filesystem::path& dir) {
  std::int64_t total = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec)) total += static_cast<std::int64_t>(entry.file_size(ec));
  }
  return total;
}

}  // namespace

FrameStore::FrameStore(const std::filesystem::path& database)
    : database_(database), thread_([this] { loop(); }) {}

FrameStore::~FrameStore() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::filesystem::path FrameStore::locate(const std::filesystem::path& database,
                                         const std::string& folder) {
  return database.parent_path() / folder;
}

void FrameStore::removeRun(const std::filesystem::path& database, std::int64_t run) {
  std::error_code ec;
  std::filesystem::remove_all(frameRoot(database) / runFolder(run), ec);
}

std::string FrameStore::store(std::int64_t run, int seq, std::shared_ptr<const RgbdFrame> frame) {
  const std::string relative = (frameRoot(database_).filename() / frameFolder(run, seq)).string();
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(Job{run, seq, locate(database_, relative), std::move(frame)});
  }
  changed_.notify_all();
  return relative;
}

std::vector<FrameStore::Written> FrameStore::takeWritten() {
  std::lock_guard lock(mutex_);
  std::vector<Written> out;
  out.swap(written_);
  return out;
}

void FrameStore::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.empty() && !busy_; });
}

void FrameStore::loop() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, with everything written
      job = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
    }
    Written done{job.run, job.seq, 0, ""};
    std::filesystem::path partial = job.folder;
    partial += ".partial";
    std::error_code ec;
    try {
      std::filesystem::remove_all(partial, ec);
      writeFrame(partial, *job.frame);
      std::filesystem::remove_all(job.folder, ec);
      std::filesystem::rename(partial, job.folder);
      done.bytes = folderBytes(job.folder);
    } catch (const std::exception& e) {
      std::filesystem::remove_all(partial, ec);
      done.error = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      written_.push_back(std::move(done));
      busy_ = false;
    }
    changed_.notify_all();
  }
}

}  // namespace busboy
