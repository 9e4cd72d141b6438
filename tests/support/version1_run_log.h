// A run log file as busboy 0.1's console wrote it (schema version 1): the tables and one finished
// run with its first action. The schema tests upgrade it; the fuzz seeds start from it.
#pragma once

#include <array>

namespace busboy::test {

inline constexpr std::array<const char*, 6> kVersion1RunLog = {
    "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, started_at TEXT NOT NULL, ended_at TEXT,"
    " status TEXT NOT NULL CHECK (status IN ('running', 'done', 'aborted', 'faulted', 'interrupted')),"
    " policy TEXT NOT NULL, parameters TEXT NOT NULL, mode TEXT NOT NULL, seed TEXT NOT NULL,"
    " scene TEXT NOT NULL, cell TEXT NOT NULL, time_s REAL, actions INTEGER, trips INTEGER, binned INTEGER,"
    " dropped INTEGER, left_on_table INTEGER, failures INTEGER, opt REAL, cleared INTEGER, fault TEXT)",
    "CREATE TABLE actions (run_id INTEGER NOT NULL REFERENCES runs(id), row INTEGER NOT NULL,"
    " action_index INTEGER NOT NULL, action TEXT NOT NULL, kind TEXT NOT NULL, reason TEXT NOT NULL,"
    " predicted_s REAL, measured_s REAL NOT NULL, outcome TEXT NOT NULL,"
    " decided_by TEXT NOT NULL CHECK (decided_by IN ('auto', 'stepped', 'approved', 'skipped')),"
    " PRIMARY KEY (run_id, row))",
    "INSERT INTO meta VALUES ('schema_version', '1')",
    "INSERT INTO runs VALUES (1, '2026-12-01T09:00:00.000Z', '2026-12-01T09:01:00.000Z', 'done', 'stack', '{}',"
    " 'auto', '7', '{}', 'simulated cell (twin)', 61.5, 2, 2, 3, 0, 0, 0, 1.5, 1, NULL)",
    "INSERT INTO actions VALUES (1, 0, 0, 'grasp [cup-1]', 'grasp', 'nearest', 30.0, 30.5, 'succeeded', 'auto')",
};

}  // namespace busboy::test
