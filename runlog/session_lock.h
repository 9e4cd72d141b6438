// Which writers of a run database are alive. Each RunLog holds an exclusive lock (flock) on a
// file of its own, <database>.sessions/<session id>.lock, for as long as it lives; the kernel
// drops the lock when the process dies, kill -9 included. A run still marked running whose
// session's lock can be taken was left by a process that is gone: it was interrupted. A run
// another live console is writing keeps its status.
#pragma once

#include <filesystem>
#include <string>

namespace busboy {

class SessionLock {
 public:
  // Makes the folder and a fresh session id, and takes its lock; throws RunLogError on failure.
  explicit SessionLock(const std::filesystem::path& database);
  SessionLock(const SessionLock&) = delete;
  SessionLock& operator=(const SessionLock&) = delete;
  SessionLock(SessionLock&&) = delete;
  SessionLock& operator=(SessionLock&&) = delete;
  ~SessionLock();  // releases the lock and removes the file

  const std::string& id() const { return id_; }

  // Whether the session `id` of the same database is gone (no process holds its lock). A session
  // with no lock file (an older busboy, a file moved from another machine) is gone.
  static bool isGone(const std::filesystem::path& database, const std::string& id);
  // Removes the lock file of a session found gone.
  static void forget(const std::filesystem::path& database, const std::string& id);

 private:
  std::filesystem::path file_;
  std::string id_;
  int fd_ = -1;
};

// <database>.sessions beside the database.
std::filesystem::path sessionFolder(const std::filesystem::path& database);

}  // namespace busboy
