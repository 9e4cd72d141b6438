// The moves CellMotion::time has planned, by where they start and where they go: a planner
// times thousands of actions that share their first moves (every action starts at home, and
// the trips built on one bare stack all begin with it), and a move's outcome depends on nothing
// else. Internal to the execution layer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include <Eigen/Geometry>

#include "model/joints.h"

namespace busboy {

// A move by its kind, its start (joints, and the commanded tool pose a straight line starts
// from) and its target tool pose, compared bit for bit.
struct MoveKey {
  std::array<std::uint64_t, 1 + kArmJoints + 12 + 12> bits{};
  MoveKey(char kind, const JointVector& from, const Eigen::Isometry3d& from_pose,
          const Eigen::Isometry3d& to);
  bool operator==(const MoveKey& other) const = default;
};

struct MoveKeyHash {
  std::size_t operator()(const MoveKey& key) const;
};

struct MoveOutcome {
  bool reached = false;
  double duration = 0.0;  // s
  JointVector end{};
  std::string reason;  // why not, when not reached
};

class MoveMemo {
 public:
  // Past this many moves the memo starts afresh, which bounds its memory (about 100 MB).
  static constexpr std::size_t kMaxMoves = std::size_t{1} << 18;

  MoveMemo() = default;
  MoveMemo(const MoveMemo&) = delete;
  MoveMemo& operator=(const MoveMemo&) = delete;
  MoveMemo(MoveMemo&&) = delete;
  MoveMemo& operator=(MoveMemo&&) = delete;
  ~MoveMemo() = default;

  // The outcome remembered for `key`, else `plan()`'s, remembered (planned outside the lock:
  // two threads may both plan a new move, and both get the same outcome).
  MoveOutcome recall(const MoveKey& key, const std::function<MoveOutcome()>& plan);
  std::optional<MoveOutcome> find(const MoveKey& key) const;
  void remember(const MoveKey& key, MoveOutcome outcome);
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::unordered_map<MoveKey, MoveOutcome, MoveKeyHash> moves_;
};

}  // namespace busboy
