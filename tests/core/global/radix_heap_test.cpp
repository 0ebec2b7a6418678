#include "global/radix_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace cellfly::core::global::detail {
namespace {

// Monotone use as in Dijkstra: every key pushed is at least the last one popped (a key below it,
// as rounding may give, is taken as that one). Checked against an ordered multiset, over many
// random runs and restarts of one heap.
TEST(RadixHeap, PopsInOrderUnderMonotoneUse) {
  std::mt19937_64 rng(20261214);
  RadixHeap heap;
  for (int run = 0; run < 200; ++run) {
    heap.restart();
    std::multiset<std::pair<double, int>> reference;
    double last = 0.0;
    int next_item = 0;
    std::uniform_real_distribution<double> step(0.0, run % 2 == 0 ? 1.0 : 1e6);
    std::uniform_int_distribution<int> pushes(0, 4);
    for (int round = 0; round < 300; ++round) {
      for (int k = pushes(rng); k > 0; --k) {
        double key = last + step(rng);
        if (run % 3 == 2) {  // a few ulps above the last popped: the lowest buckets
          std::uint64_t b = 0;
          std::memcpy(&b, &last, sizeof b);
          b += static_cast<std::uint64_t>(pushes(rng));
          std::memcpy(&key, &b, sizeof key);
        }
        if (k == 1) key = last;                                // equal to the last popped
        if (k == 2 && last > 0.0) key = last * (1.0 - 1e-15);  // a rounding below it
        heap.push(key, next_item);
        reference.emplace(std::max(key, last), next_item);
        ++next_item;
      }
      if (reference.empty()) continue;
      ASSERT_FALSE(heap.empty());
      const auto [key, item] = heap.pop();
      const auto it = reference.begin();
      ASSERT_EQ(key, it->first) << "run " << run << " round " << round;
      // Equal keys may come out in any order: remove the popped item among them.
      const auto same = reference.find({key, item});
      ASSERT_NE(same, reference.end());
      reference.erase(same);
      last = key;
    }
    while (!reference.empty()) {
      const auto [key, item] = heap.pop();
      ASSERT_EQ(key, reference.begin()->first);
      reference.erase(reference.find({key, item}));
    }
    EXPECT_TRUE(heap.empty());
  }
}

}  // namespace
}  // namespace cellfly::core::global::detail
