#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace cellfly::geometry {

/// Disjoint sets of 0 .. n-1 (union-find with path halving): the connected parts of a mesh or
/// a decomposition, and the polygons that merged triangles form.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  /// The representative of i's set.
  [[nodiscard]] int find(int i) {
    while (parent_[static_cast<std::size_t>(i)] != i) {
      parent_[static_cast<std::size_t>(i)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(i)])];
      i = parent_[static_cast<std::size_t>(i)];
    }
    return i;
  }
  /// Joins a's set into b's: b's representative represents both.
  void join_into(int a, int b) { parent_[static_cast<std::size_t>(find(a))] = find(b); }

  [[nodiscard]] std::size_t size() const { return parent_.size(); }

  /// Each element's set as a number 0 .. count-1, the sets numbered in the order of their
  /// first elements.
  [[nodiscard]] std::vector<int> labels(int& count) {
    std::vector<int> label(parent_.size(), -1);
    std::vector<int> of_root(parent_.size(), -1);
    count = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      const auto r = static_cast<std::size_t>(find(static_cast<int>(i)));
      if (of_root[r] < 0) of_root[r] = count++;
      label[i] = of_root[r];
    }
    return label;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace cellfly::geometry
