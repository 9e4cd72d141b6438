#include "execution/move_memo.h"

#include <atomic>
#include <bit>
#include <vector>

namespace busboy {

MoveKey::MoveKey(char kind, const JointVector& from, const Eigen::Isometry3d& from_pose,
                 const Eigen::Isometry3d& to) {
  std::size_t k = 0;
  bits[k++] = static_cast<unsigned char>(kind);
  for (const double q : from) bits[k++] = std::bit_cast<std::uint64_t>(q);
  for (const Eigen::Isometry3d* pose : {&from_pose, &to}) {
    const auto m = pose->matrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) bits[k++] = std::bit_cast<std::uint64_t>(m(r, c));
    }
  }
  // FNV-1a over the kind, the start joints and the target: the start pose is nearly the
  // joints' (the key still compares it), and a shorter hash is a quicker lookup.
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::uint64_t w) {
    h ^= w;
    h *= 1099511628211ULL;
  };
  for (std::size_t w = 0; w < 1 + kArmJoints; ++w) mix(bits[w]);
  for (std::size_t w = 1 + kArmJoints + 12; w < bits.size(); ++w) mix(bits[w]);
  hash = static_cast<std::size_t>(h ^ (h >> 29));
}

namespace {

// A thread's own table of the reached moves it recalled last (MoveMemo::recall).
struct RecentMove {
  std::uint64_t memo = 0;  // the memo's id; 0: empty
  std::size_t hash = 0;
  std::array<std::uint64_t, MoveKey::kWords> bits{};
  double duration = 0.0;
  JointVector end{};
};
// About 5.2 MB per thread: 2^14 made the 2000-episode evaluation 0.1 s faster than 2^12, and 2^16
// 0.1 s slower (cache misses).
constexpr std::size_t kRecentMoves = 16384;

std::vector<RecentMove>& recentMoves() {
  thread_local std::vector<RecentMove> recent(kRecentMoves);
  return recent;
}

std::atomic<std::uint64_t> next_memo_id{1};

}  // namespace

MoveMemo::MoveMemo() : id_(next_memo_id.fetch_add(1)) {}

MoveOutcome MoveMemo::recall(const MoveKey& key, const std::function<MoveOutcome()>& plan) {
  RecentMove& recent = recentMoves()[key.hash % kRecentMoves];
  if (recent.memo == id_ && recent.hash == key.hash && recent.bits == key.bits)
    return MoveOutcome{true, recent.duration, recent.end, {}};
  std::optional<MoveOutcome> known = find(key);
  if (!known) {
    known = plan();
    remember(key, *known);
  }
  if (known->reached) recent = RecentMove{id_, key.hash, key.bits, known->duration, known->end};
  return std::move(*known);
}

std::optional<MoveOutcome> MoveMemo::find(const MoveKey& key) const {
  const Shard& shard = shardOf(key);
  const std::lock_guard lock(shard.mutex);
  const auto it = shard.moves.find(key);
  if (it == shard.moves.end()) return std::nullopt;
  return it->second;
}

void MoveMemo::remember(const MoveKey& key, MoveOutcome outcome) {
  Shard& shard = shardOf(key);
  const std::lock_guard lock(shard.mutex);
  if (shard.moves.size() >= kMaxMoves / kShards) shard.moves.clear();
  shard.moves.emplace(key, std::move(outcome));
}

std::size_t MoveMemo::size() const {
  std::size_t total = 0;
  for (const Shard& shard : shards_) {
    const std::lock_guard lock(shard.mutex);
    total += shard.moves.size();
  }
  return total;
}

}  // namespace busboy
