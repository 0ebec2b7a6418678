#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/core/planner.hpp"

namespace cellfly::core::baselines {

struct Method2Options {
  int quantisation = 8;                 ///< Q, points per lens (>= 1)
  std::size_t max_points = 20'000'000;  ///< LimitError beyond this many quantised points
  std::size_t max_edges = 400'000'000;  ///< LimitError beyond this many graph edges
};

/// The first q terms of 1/2, 0, 1, 1/4, 3/4, 1/8, 3/8, 5/8, 7/8, 1/16, ...: parameters along a
/// lens's chord. The set for q is contained in the set for any larger q.
std::vector<double> dyadic_parameters(int q);

/// The quantised points of the handover region of two disks: q points on the chord joining
/// the two corners (the part of the radical axis inside both disks, where nearest-station
/// handovers happen), at dyadic_parameters(q) from corner 0 to corner 1. Tangent disks give
/// their touching point; nested, coincident or disjoint disks give none.
std::vector<Vec2> quantise_lens(const Disk& a, const Disk& b, int q);

/// Counters of the last plan.
struct Method2Stats {
  std::size_t points = 0;  ///< graph vertices besides start and goal
  std::size_t edges = 0;   ///< directed point pairs sharing a disk, summed over disks
};

/// Method II of Zhang, Zeng and Zhang 2019 ([36]): quantise every lens into Q points; join
/// two points (or the start or goal) when some disk contains both, so that the segment lies in
/// that disk; Dijkstra. O(L^4 Q^2) edges in the worst case, as the paper says. Nested
/// quantisation makes the length non-increasing as Q grows; it approaches the optimum because
/// the optimal path crosses from station to station on these chords.
class Method2Planner final : public Planner {
 public:
  explicit Method2Planner(Method2Options options = {});
  [[nodiscard]] std::string name() const override { return "method2"; }
  PlanResult plan(const Scenario& scenario) override;
  [[nodiscard]] const Method2Stats& last_stats() const { return stats_; }

 private:
  Method2Options options_;
  Method2Stats stats_;
};

}  // namespace cellfly::core::baselines
