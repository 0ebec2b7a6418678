#pragma once

#include <algorithm>
#include <vector>

#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global::detail {

/// What a search over the coverage returns: the shortest path as its bends.
struct SearchPath {
  bool found = false;
  double length = 0.0;      ///< the optimum
  std::vector<Vec2> bends;  ///< start, the corners where the path bends, goal

  /// Drops repeated points (within tol) from the bends, keeping start and goal even when they
  /// coincide.
  void drop_repeated_bends(double tol, const Vec2& goal) {
    bends.erase(
        std::unique(bends.begin(), bends.end(), [&](const Vec2& x, const Vec2& y) { return (x - y).norm() <= tol; }),
        bends.end());
    if (bends.size() == 1) bends.push_back(goal);  // start == goal
  }
};

}  // namespace cellfly::core::global::detail
