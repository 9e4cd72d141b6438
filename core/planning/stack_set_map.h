// A map keyed by a set of stacks (StackSet), for the lookups the candidate builder and its
// dominance tests make by the million per decision. Open addressing with linear probing over a
// power-of-two table: std::unordered_map allocates a node per entry and chases a pointer per
// lookup, which made FreeSplits' memo a tenth of findOptimum's time. Internal to the planning
// layer.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "planning/trip_candidates.h"

namespace busboy {

template <typename T>
class StackSetMap {
 public:
  StackSetMap() = default;
  StackSetMap(const StackSetMap&) = default;
  StackSetMap& operator=(const StackSetMap&) = default;
  // A map moved from is empty, and can be used as such.
  StackSetMap(StackSetMap&& other) noexcept
      : slots_(std::exchange(other.slots_, {})), size_(std::exchange(other.size_, 0)) {}
  StackSetMap& operator=(StackSetMap&& other) noexcept {
    slots_ = std::exchange(other.slots_, {});
    size_ = std::exchange(other.size_, 0);
    return *this;
  }
  ~StackSetMap() = default;

  // The value of `key`, or nullptr; valid until the next emplace.
  T* find(StackSet key) {
    if (size_ == 0) return nullptr;
    Slot& slot = slots_[probe(key)];
    return slot.value ? &*slot.value : nullptr;
  }
  const T* find(StackSet key) const {
    if (size_ == 0) return nullptr;
    const Slot& slot = slots_[probe(key)];
    return slot.value ? &*slot.value : nullptr;
  }
  // The value of `key`, made from `value` if it has none; and whether it was made.
  std::pair<T*, bool> emplace(StackSet key, T value) {
    if (T* known = find(key)) return {known, false};
    // At most half full, so that a probe ends soon at a free slot.
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& slot = slots_[probe(key)];
    slot.key = key;
    slot.value.emplace(std::move(value));
    ++size_;
    return {&*slot.value, true};
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kFirstCapacity = 64;
  struct Slot {
    StackSet key = 0;
    std::optional<T> value;  // empty: a free slot
  };

  // The slot that holds `key`, or the free one where it would go (there is one: at most half
  // of the slots hold a value).
  std::size_t probe(StackSet key) const {
    const std::size_t mask = slots_.size() - 1;
    // Fibonacci hashing: the high bits of the product, so sets that differ in a low bit land
    // far apart.
    std::size_t at = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >>
                                              (64 - std::countr_zero(slots_.size())));
    while (slots_[at].value && slots_[at].key != key) at = (at + 1) & mask;
    return at;
  }
  // Twice the slots (a power of two), each value moved to where it now probes.
  void grow() {
    std::vector<Slot> old =
        std::exchange(slots_, std::vector<Slot>(std::max(kFirstCapacity, 2 * slots_.size())));
    for (Slot& slot : old) {
      if (!slot.value) continue;
      Slot& to = slots_[probe(slot.key)];
      to.key = slot.key;
      to.value = std::move(slot.value);
    }
  }

  std::vector<Slot> slots_;  // none until the first value
  std::size_t size_ = 0;
};

}  // namespace busboy
