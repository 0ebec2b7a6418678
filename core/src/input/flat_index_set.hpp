#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cellfly::core {

/// A set of indices into the caller's array, found by a hash and an equality on the elements
/// they index: open addressing with linear probing in one flat array (one cache miss per
/// lookup, no allocation per element), for the millions of rows of an OpenCelliD export.
class FlatIndexSet {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// The index of an element equal to the one `hash` belongs to (`equal(index)` says whether
  /// the element at index is it), or kNone.
  template <class Equal>
  [[nodiscard]] std::uint32_t find(std::uint64_t hash, Equal equal) const {
    if (slots_.empty()) return kNone;
    for (std::size_t at = hash & mask_;; at = (at + 1) & mask_) {
      const Slot& s = slots_[at];
      if (s.index == kNone) return kNone;
      if (s.hash == hash && equal(s.index)) return s.index;
    }
  }

  /// Adds `index` (not already present) with its element's hash.
  void insert(std::uint64_t hash, std::uint32_t index) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    place({hash, index});
    ++size_;
  }

  /// Replaces the stored index `old` of hash `hash` by `index` (the same element's).
  void replace(std::uint64_t hash, std::uint32_t old, std::uint32_t index) {
    for (std::size_t at = hash & mask_;; at = (at + 1) & mask_) {
      if (slots_[at].index == old) {
        slots_[at].index = index;
        return;
      }
    }
  }

  /// A well-mixed 64-bit hash of `x` (SplitMix64's finaliser).
  [[nodiscard]] static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    std::uint32_t index = kNone;
  };

  void place(Slot slot) {
    std::size_t at = slot.hash & mask_;
    while (slots_[at].index != kNone) at = (at + 1) & mask_;
    slots_[at] = slot;
  }

  void grow() {
    std::vector<Slot> old(slots_.empty() ? 1024 : 2 * slots_.size());
    old.swap(slots_);
    mask_ = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.index != kNone) place(s);
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace cellfly::core
