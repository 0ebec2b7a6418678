#pragma once

#include <cstddef>

#include "cellfly/core/planner.hpp"

namespace cellfly::core::visibility {

struct VisibilityOptions {
  std::size_t max_corners = 2'000'000;  ///< LimitError beyond this many union corners
  bool goal_heuristic = true;           ///< A* with the straight-line distance to the goal (else Dijkstra)
  bool tangent_pruning = true;          ///< skip edges along which no shortest path can bend at a corner
};

/// Counters of the last plan, for benchmarks and docs.
struct VisibilityStats {
  std::size_t corners = 0;        ///< corners of the union's boundary (graph vertices besides s, t)
  std::size_t expansions = 0;     ///< vertices settled by the search
  std::size_t segment_tests = 0;  ///< segment-in-union tests performed
};

/// The reference exact method (docs/math.md section 6 "Global optimum"): the shortest start-goal path inside
/// the union of the coverage disks bends only at corners of the union's boundary, so it is a
/// shortest path in the visibility graph on {start, goal} and those corners, an edge when
/// the segment lies in the union. The graph is searched by A* with the straight-line
/// heuristic, building edges only when a vertex is settled and only where they can improve
/// a distance. The answer's association is the nearest-station one along the path.
class VisibilityPlanner final : public Planner {
 public:
  explicit VisibilityPlanner(VisibilityOptions options = {}) : options_(options) {}
  [[nodiscard]] std::string name() const override { return "visibility"; }
  PlanResult plan(const Scenario& scenario) override;
  [[nodiscard]] const VisibilityStats& last_stats() const { return stats_; }

 private:
  VisibilityOptions options_;
  VisibilityStats stats_;
};

}  // namespace cellfly::core::visibility
