// One QtSql connection to a run database, with its schema brought to this build's version.
//
// Versions: each migration is one step from version N to N+1, run in a transaction; an older
// file is upgraded in place, step by step, and a newer one is refused with the versions this
// build reads. Version 1 held runs and actions; version 2 adds the frames and events tables,
// the runs' source (live or batch), batch configuration, tier, scene index, table label,
// simulated flag, elapsed time and writer session, and the actions' action JSON, frame, arm
// joints, start time and effects.
//
// Threading: a connection belongs to the thread that opened it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

class QSqlQuery;

namespace busboy {

class RunLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kRunLogSchemaVersion = 2;
inline constexpr int kOldestRunLogSchemaVersion = 1;

class RunDatabase {
 public:
  // Opens (creating it and its folder if needed) and migrates. Throws RunLogError naming the
  // file: it cannot be opened, is no SQLite database, or has a version newer than this build's.
  explicit RunDatabase(const std::filesystem::path& path);
  RunDatabase(const RunDatabase&) = delete;
  RunDatabase& operator=(const RunDatabase&) = delete;
  RunDatabase(RunDatabase&&) = delete;
  RunDatabase& operator=(RunDatabase&&) = delete;
  ~RunDatabase();

  const std::filesystem::path& path() const { return path_; }
  // The QtSql connection's name (QSqlDatabase::database(name)).
  const std::string& connection() const { return connection_; }
  int versionOnOpen() const { return version_on_open_; }

  // A query on this connection.
  QSqlQuery query() const;
  // Runs `sql`; throws RunLogError with the file, the error and the statement.
  void exec(const std::string& sql) const;
  // Runs a prepared query; throws RunLogError with the file, `what` and the error.
  void exec(QSqlQuery& query, const std::string& what) const;

 private:
  void migrate();
  // The file's schema version (0: a new file); throws for one this build cannot read.
  int storedVersion() const;

  std::filesystem::path path_;
  std::string connection_;
  int version_on_open_ = 0;
};

}  // namespace busboy
