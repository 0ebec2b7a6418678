#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::verify {

using core::Vec2;

/// A trajectory to check, from any source: waypoints, and optionally the association sequence
/// it claims and a time at each waypoint.
struct Trajectory {
  std::vector<Vec2> waypoints;  ///< at least two, finite
  std::vector<int> sequence;    ///< 0-based station indices (empty: none given)
  std::vector<double> times;    ///< seconds, one per waypoint, non-decreasing (empty: none given)
};

/// What check_trajectory reads of a network, built once for many checks: the stations' disks
/// in a DiskIndex, a second index of the disks enlarged by 1 mm + 1e-6 R for the candidates of
/// the exact test (so that the double-precision query, whose tolerance is about 1e-9 m, cannot
/// miss a disk that truly touches a segment: queried on pieces of at most 1e4 times the least
/// radius, its rounding stays far below the enlargement), and the `global` method's
/// GlobalNetwork for the optimum.
class PreparedNetwork {
 public:
  explicit PreparedNetwork(const core::Scenario& scenario);
  [[nodiscard]] const std::vector<core::Disk>& disks() const { return disks_; }
  [[nodiscard]] const geometry::DiskIndex& index() const { return index_; }
  [[nodiscard]] const geometry::DiskIndex& candidates() const { return candidates_; }
  [[nodiscard]] const core::global::GlobalNetwork& network() const { return *network_; }
  /// Longer segments are queried for candidates piece by piece (1e4 times the least radius).
  [[nodiscard]] double max_query_length() const { return max_query_length_; }

 private:
  std::vector<core::Disk> disks_;
  geometry::DiskIndex index_;
  geometry::DiskIndex candidates_;
  std::unique_ptr<core::global::GlobalNetwork> network_;
  double max_query_length_ = 0.0;
};

/// A maximal stretch of the path outside the coverage, merged across waypoints.
struct UncoveredStretch {
  Vec2 from{0.0, 0.0};  ///< where the path leaves the coverage (a covered point on a circle, or an uncovered path end)
  Vec2 to{0.0, 0.0};    ///< where it comes back (or the uncovered end)
  double length = 0.0;  ///< approximate (double)
  double max_violation_m = 0.0;   ///< rigorous upper bound on the distance of its points from the coverage
  std::size_t first_segment = 0;  ///< segment index (waypoint i -> i+1) where it starts
  std::vector<Vec2> points;       ///< the stretch as a polyline: from, the waypoints it passes, to
};

/// A piece of the path with its serving station: the one of least power distance
/// |x - g|^2 - R^2 (the nearest for equal radii; docs/model.md), -1 where uncovered.
struct ServedLeg {
  int station = -1;
  Vec2 from{0.0, 0.0};
  Vec2 to{0.0, 0.0};
  double length = 0.0;
};

struct HandoverPoint {
  Vec2 point{0.0, 0.0};
  int from = -1;
  int to = -1;
};

/// The shortest path between the trajectory's own end points (the `global` method).
struct OptimumCheck {
  double length = 0.0;
  /// Proved: no path between the end points in the coverage is shorter
  /// (lower_bound_over_sequences, for networks within its budget); none otherwise, `global`
  /// giving no bound of its own.
  std::optional<double> lower_bound;
  std::string lower_bound_note;  ///< why there is no lower_bound, when there is none
  double upper_bound = 0.0;      ///< the optimum's path length rounded up
  bool feasible = false;         ///< exact: the optimum's path lies in the coverage
  /// feasible, and upper_bound - lower_bound <= 1e-9 upper_bound: the optimum, proved
  bool proved = false;
  std::vector<Vec2> waypoints;
  std::vector<int> sequence;
};

/// The optimum of P3(B) for the trajectory's own sequence B (core::sequence_exact).
struct SequenceOptimumCheck {
  double length = 0.0;       ///< the solver's optimum
  double lower_bound = 0.0;  ///< proved dual bound: no path for B is shorter
  double upper_bound = 0.0;  ///< length of the solver's path, feasible for B (within tolerance.hpp)
  bool certified = false;    ///< upper_bound - lower_bound within 1e-9 relative
  std::vector<Vec2> points;
};

struct TrajectoryCheck {
  bool feasible = false;                          ///< exact: every segment lies in the union of the closed disks
  double length = 0.0;                            ///< double sum of the segment lengths
  std::array<double, 2> length_bounds{0.0, 0.0};  ///< rigorous: lo <= exact length <= hi
  std::optional<Vec2> first_uncovered;            ///< where the path first leaves the coverage
  std::vector<UncoveredStretch> uncovered;
  double uncovered_length = 0.0;  ///< approximate
  double max_violation_m = 0.0;   ///< rigorous upper bound over the uncovered stretches (0 when feasible)
  /// Least signed distance from the path to the coverage boundary over the path, positive
  /// inside: approximate (double; max over nearby disks of R - |x - g|, evaluated where the
  /// serving station changes and at the path's vertices, so exact up to rounding for equal
  /// radii and a lower estimate otherwise).
  double min_margin_m = 0.0;
  std::vector<ServedLeg> legs;
  std::vector<HandoverPoint> handovers;
  std::optional<OptimumCheck> optimum;                   ///< none when the end points are not connected in the coverage
  std::string optimum_status;                            ///< core::to_string of the optimum's PlanStatus
  std::optional<double> gap;                             ///< (length - optimum) / optimum, when the optimum is positive
  std::optional<SequenceOptimumCheck> sequence_optimum;  ///< when a feasible sequence is given
  std::optional<double> duration_s;                      ///< with times: last - first
  std::optional<double> max_speed;                       ///< with times: the largest segment length / time step, m/s
  std::vector<std::string> warnings;
  double wall_time_s = 0.0;
};

/// Checks a trajectory against a scenario's coverage. Throws std::invalid_argument on a
/// malformed trajectory (fewer than two waypoints, a non-finite value, a station index out of
/// range, times of the wrong count or decreasing). The optimum is network.network()'s query
/// with `workspace` (made for that network; one per thread): for many checks on one network.
TrajectoryCheck check_trajectory(const PreparedNetwork& network, core::global::QueryWorkspace& workspace,
                                 const core::Scenario& scenario, const Trajectory& trajectory);
/// The same with a query workspace made for this check.
TrajectoryCheck check_trajectory(const PreparedNetwork& network, const core::Scenario& scenario,
                                 const Trajectory& trajectory);
/// The same, preparing the network first.
TrajectoryCheck check_trajectory(const core::Scenario& scenario, const Trajectory& trajectory);

}  // namespace cellfly::verify
