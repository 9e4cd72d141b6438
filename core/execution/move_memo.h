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
  static constexpr std::size_t kWords = 1 + kArmJoints + 12 + 12;
  std::array<std::uint64_t, kWords> bits{};
  std::size_t hash = 0;  // of the bits, made once: it picks the memo's shard and bucket
  MoveKey(char kind, const JointVector& from, const Eigen::Isometry3d& from_pose,
          const Eigen::Isometry3d& to);
  bool operator==(const MoveKey& other) const { return bits == other.bits; }
};

struct MoveKeyHash {
  std::size_t operator()(const MoveKey& key) const { return key.hash; }
};

struct MoveOutcome {
  bool reached = false;
  double duration = 0.0;  // s
  JointVector end{};
  std::string reason;  // why not, when not reached
};

// Split into shards by the key's hash, each with its own lock, so that the threads of an
// evaluation sharing one cell seldom wait for each other.
class MoveMemo {
 public:
  // At most this many moves, about 13 MB: a shard that fills up starts afresh. Small on
  // purpose: the moves a planner repeats are those of the table it is on, and a larger memo
  // only costs cache misses and clearing (2^18 moves made the 2000-episode evaluation 1.5 s
  // slower than 2^15, and 2^14 to 2^16 were all within its noise).
  static constexpr std::size_t kMaxMoves = std::size_t{1} << 15;
  static constexpr std::size_t kShards = 64;

  MoveMemo();
  MoveMemo(const MoveMemo&) = delete;
  MoveMemo& operator=(const MoveMemo&) = delete;
  MoveMemo(MoveMemo&&) = delete;
  MoveMemo& operator=(MoveMemo&&) = delete;
  ~MoveMemo() = default;

  // The outcome remembered for `key`, else `plan()`'s, remembered (planned outside the lock:
  // two threads may both plan a new move, and both get the same outcome). Each thread also
  // keeps the reached moves it recalled last in a small table of its own, by the key's hash,
  // which it reads without a lock.
  MoveOutcome recall(const MoveKey& key, const std::function<MoveOutcome()>& plan);
  std::optional<MoveOutcome> find(const MoveKey& key) const;
  void remember(const MoveKey& key, MoveOutcome outcome);
  std::size_t size() const;

 private:
  struct Shard {
    mutable std::mutex mutex;
    std::unordered_map<MoveKey, MoveOutcome, MoveKeyHash> moves;
  };
  // The hash's high bits: its low bits pick the bucket within the shard.
  Shard& shardOf(const MoveKey& key) { return shards_[(key.hash >> 58) % kShards]; }
  const Shard& shardOf(const MoveKey& key) const { return shards_[(key.hash >> 58) % kShards]; }

  std::array<Shard, kShards> shards_;
  std::uint64_t id_;  // tells this memo's moves in a thread's own table from another's
};

}  // namespace busboy
