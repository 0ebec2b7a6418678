#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// The coverage nearest to a point outside it.
struct NearestCoverage {
  int station = -1;       ///< index of the station whose disk is nearest
  double distance = 0.0;  ///< metres from the point to that disk, max(0, |p - c| - r)
  Vec2 point{0.0, 0.0};   ///< the disk's point nearest to the point
};

/// An outage between two stations' disks: their least distance max(0, |ci - cj| - ri - rj)
/// and the two nearest points, on the segment between the centres.
struct CoverageGap {
  int from = -1;
  int to = -1;
  double distance = 0.0;
  Vec2 from_point{0.0, 0.0};
  Vec2 to_point{0.0, 0.0};
};

/// Why an infeasible scenario has no path, and by how much.
struct InfeasibilityDiagnosis {
  std::optional<NearestCoverage> start;  ///< set when the start is uncovered
  std::optional<NearestCoverage> goal;   ///< set when the goal is uncovered
  /// Start and goal covered but disconnected: over all chains of coverage components from the
  /// start's to the goal's, the least possible largest gap between consecutive components
  /// (the least outage a UAV must fly to connect them), and the gap that sets it.
  std::optional<CoverageGap> bottleneck;
  /// Every positive gap along one chain that attains the bottleneck, start to goal.
  std::vector<CoverageGap> outages;
  std::string note;  ///< why there is no gap to report, if there is none
};

/// The gaps between the stations' disks as a minimum spanning tree of the complete graph of
/// gaps, built by Kruskal's algorithm over the pairs of geometry::apollonius_neighbours (which
/// hold such a tree): O(n log n) time and O(n) memory, exact up to the rounding of the gaps.
/// Its path between two stations is a bottleneck (minimax) path in the complete graph of gaps.
class CoverageGapTree {
 public:
  explicit CoverageGapTree(const Scenario& scenario);
  /// The gaps (zero between overlapping disks) along the tree path from station a to b.
  [[nodiscard]] std::vector<CoverageGap> path_gaps(int a, int b) const;

 private:
  const Scenario* scenario_;
  std::vector<int> parent_;  ///< parent in the tree rooted at station 0; -1 at the root
};

/// The gap between stations i and j of `scenario`.
CoverageGap coverage_gap(const Scenario& scenario, int i, int j);

/// Diagnoses the start -> goal pair of an infeasible plan with status `status` (Planned gives
/// an empty diagnosis). `tree` serves several queries on one network; when null, one is built
/// if the pair is disconnected.
InfeasibilityDiagnosis diagnose_infeasible(const Scenario& scenario, Vec2 start, Vec2 goal, PlanStatus status,
                                           const CoverageGapTree* tree = nullptr);

}  // namespace cellfly::core
