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
    size_ = 0;
    last_ = 0;
  }
  void push(double key, int item) {
    const std::uint64_t k = std::max(bits(key), last_);
    buckets_[bucket(k)].push_back({k, item});
    ++size_;
  }
  std::pair<double, int> pop() {
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;
      std::vector<Entry>& from = buckets_[i];
      last_ = std::min_element(from.begin(), from.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; })->key;
      for (const Entry& e : from) buckets_[bucket(e.key)].push_back(e);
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
  std::array<std::vector<Entry>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace cellfly::core::global::detail
