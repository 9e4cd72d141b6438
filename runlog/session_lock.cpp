#include "session_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <sstream>

#include "run_database.h"

namespace busboy {
namespace {

std::filesystem::path lockFile(const std::filesystem::path& database, const std::string& id) {
  return sessionFolder(database) / (id + ".lock");
}

// A session id no other process can have chosen: the pid and random bits.
std::string freshId() {
  std::random_device device;
  std::ostringstream out;
  out << getpid() << '-' << std::hex << device() << device();
  return out.str();
}

bool safeId(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  for (char c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') return false;
  }
  return true;
}

}  // namespace

std::filesystem::path sessionFolder(const std::filesystem::path& database) {
  std::filesystem::path folder = database;
  folder += ".sessions";
  return folder;
}

SessionLock::SessionLock(const std::filesystem::path& database) : id_(freshId()) {
  std::error_code ec;
  std::filesystem::create_directories(sessionFolder(database), ec);
  file_ = lockFile(database, id_);
  fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RunLogError(file_.string() + ": cannot make the session lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    throw RunLogError(file_.string() + ": cannot take the session lock: " + std::strerror(err));
  }
}

SessionLock::~SessionLock() {
  std::error_code ec;
  std::filesystem::remove(file_, ec);
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

bool SessionLock::isGone(const std::filesystem::path& database, const std::string& id) {
  if (!safeId(id)) return true;
  const int fd = ::open(lockFile(database, id).c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return true;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // drops the lock taken just now, if it was
  return free;
}

void SessionLock::forget(const std::filesystem::path& database, const std::string& id) {
  if (!safeId(id)) return;
  std::error_code ec;
  std::filesystem::remove(lockFile(database, id), ec);
}

}  // namespace busboy
