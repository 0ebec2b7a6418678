#pragma once

#include <vector>

#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global::detail {

/// What a search over the coverage returns: the shortest path as its bends.
struct SearchPath {
  bool found = false;
  double length = 0.0;      ///< the optimum
  std::vector<Vec2> bends;  ///< start, the corners where the path bends, goal
};

}  // namespace cellfly::core::global::detail
