#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace cellfly::core::global::detail {

/// A monotone priority queue (a radix heap, Ahuja, Mehlhorn, Orlin and Tarjan 1990) for Dijkstra
/// and A* with a consistent bound: keys are non-negative doubles, whose bit patterns order like
/// the values, and a key pushed below the last one popped (only by rounding) is taken as that one.
class RadixHeap {
 public:
  [[nodiscard]] bool empty() const { return size_ == 0; }
  /// Makes an emptied heap ready for a new search from key 0, keeping its buckets' storage.
  void restart() {
    for (std::vector<Entry>& b : buckets_) b.clear();
    filled_ = 0;
    size_ = 0;
    last_ = 0;
  }
  void push(double key, int item) {
    const std::uint64_t k = std::max(bits(key), last_);
    put({k, item});
    ++size_;
  }
  std::pair<double, int> pop() {
    if (buckets_[0].empty()) {
      // The first filled bucket above 0 (filled_ has bit i - 1 for bucket i).
      const auto i = static_cast<std::size_t>(__builtin_ctzll(filled_)) + 1;
      std::vector<Entry>& from = buckets_[i];
      filled_ &= filled_ - 1;
      last_ =
          std::min_element(from.begin(), from.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; })->key;
      for (const Entry& e : from) put(e);  // each into a bucket below i
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    double key = 0.0;
    std::memcpy(&key, &e.key, sizeof key);
    return {key, e.item};
  }

 private:
  struct Entry {
    std::uint64_t key;
    int item;
  };
  static std::uint64_t bits(double key) {
    std::uint64_t k = 0;
    std::memcpy(&k, &key, sizeof k);
    return k;
  }
  [[nodiscard]] std::size_t bucket(std::uint64_t k) const {
    return k == last_ ? 0 : static_cast<std::size_t>(64 - __builtin_clzll(k ^ last_));
  }
  void put(const Entry& e) {
    const std::size_t b = bucket(e.key);
    buckets_[b].push_back(e);
    if (b > 0) filled_ |= std::uint64_t{1} << (b - 1);
  }
  std::array<std::vector<Entry>, 65> buckets_;
  std::uint64_t filled_ = 0;  // bit i - 1 set while bucket i (1..64) holds entries
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace cellfly::core::global::detail
