#pragma once

#include <optional>
#include <vector>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/rng.hpp"

namespace cellfly::testing {

/// A random simple U0 -> UF path of the association graph (a random walk that never revisits
/// a station and may stop at any goal-covering station), or nothing after a few failed tries.
inline std::optional<std::vector<int>> random_sequence(const core::AssociationGraph& g, core::Rng& rng,
                                                       std::size_t max_length = 12) {
  if (g.start_stations().empty() || g.goal_stations().empty()) return std::nullopt;
  auto pick = [&](const std::vector<int>& from) {
    return from[std::min(from.size() - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(from.size())))];
  };
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::vector<int> seq{pick(g.start_stations())};
    std::vector<char> used(g.size(), 0);
    used[static_cast<std::size_t>(seq.back())] = 1;
    while (seq.size() <= max_length) {
      if (g.covers_goal(seq.back()) && rng.uniform() < 0.4) return seq;
      std::vector<int> next;
      for (int w : g.neighbours(seq.back()))
        if (!used[static_cast<std::size_t>(w)]) next.push_back(w);
      if (next.empty()) break;
      seq.push_back(pick(next));
      used[static_cast<std::size_t>(seq.back())] = 1;
    }
    if (g.covers_goal(seq.back()) && seq.size() <= max_length) return seq;
  }
  return std::nullopt;
}

}  // namespace cellfly::testing
