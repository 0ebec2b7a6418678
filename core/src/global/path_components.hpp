#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cellfly/geometry/bridge_tree.hpp"

namespace cellfly::core::global::detail {

/// The components of a bridge forest that a shortest path between two sets of cells may use
/// (those on the forest's path between theirs: it crosses no bridge twice), as marks equal to
/// the current query's stamp, reused from query to query.
class PathComponents {
 public:
  /// The marks of one query: allowed[component] == stamp.
  struct Marks {
    const std::uint32_t* allowed;
    std::uint32_t stamp;
  };

  /// Sizes the marks for `tree` (mark does so when needed).
  void prepare(const geometry::BridgeTree& tree) { (void)mark(tree, {}, {}); }

  /// Marks the components between cells `from_cells` and cells `to_cells` of `tree`.
  Marks mark(const geometry::BridgeTree& tree, const std::vector<int>& from_cells, const std::vector<int>& to_cells) {
    if (++stamp_ == 0) {
      std::fill(allowed_.begin(), allowed_.end(), 0U);
      stamp_ = 1;
    }
    std::vector<int> from;
    std::vector<int> to;
    for (int c : from_cells) from.push_back(tree.component[static_cast<std::size_t>(c)]);
    for (int c : to_cells) to.push_back(tree.component[static_cast<std::size_t>(c)]);
    geometry::mark_paths(tree, from, to, allowed_, stamp_);
    return {allowed_.data(), stamp_};
  }

 private:
  std::vector<std::uint32_t> allowed_;
  std::uint32_t stamp_ = 0;
};

}  // namespace cellfly::core::global::detail
