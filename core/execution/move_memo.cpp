#include "execution/move_memo.h"

#include <bit>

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
}

std::size_t MoveKeyHash::operator()(const MoveKey& key) const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the words
  for (const std::uint64_t w : key.bits) {
    h ^= w;
    h *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 32));
}

MoveOutcome MoveMemo::recall(const MoveKey& key, const std::function<MoveOutcome()>& plan) {
  if (std::optional<MoveOutcome> known = find(key)) return std::move(*known);
  MoveOutcome outcome = plan();
  remember(key, outcome);
  return outcome;
}

std::optional<MoveOutcome> MoveMemo::find(const MoveKey& key) const {
  const std::lock_guard lock(mutex_);
  const auto it = moves_.find(key);
  if (it == moves_.end()) return std::nullopt;
  return it->second;
}

void MoveMemo::remember(const MoveKey& key, MoveOutcome outcome) {
  const std::lock_guard lock(mutex_);
  if (moves_.size() >= kMaxMoves) moves_.clear();
  moves_.emplace(key, std::move(outcome));
}

std::size_t MoveMemo::size() const {
  const std::lock_guard lock(mutex_);
  return moves_.size();
}

}  // namespace busboy
