#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// Outcome of a plan. Everything but Planned is an infeasible scenario: a valid answer.
enum class PlanStatus {
  Planned,
  StartUncovered,  ///< no station covers the take-off point
  GoalUncovered,   ///< no station covers the landing point
  Disconnected,    ///< start and goal are in different components of the coverage
};
std::string_view to_string(PlanStatus status);

/// Proposition 1's two kinds of handover point.
enum class HandoverKind { NonTurning, Turning };
std::string_view to_string(HandoverKind kind);

struct Handover {
  Vec2 point{0.0, 0.0};
  int from = -1;  ///< station index (0-based) being left
  int to = -1;    ///< station index being joined
  HandoverKind kind = HandoverKind::NonTurning;
};

struct PlanStats {
  long iterations = 0;           ///< sweeps of the handover iteration (best sequence)
  long total_iterations = 0;     ///< over every sequence evaluated
  long sequences_evaluated = 0;  ///< complete sequences whose handovers were optimised
  long sequences_pruned = 0;     ///< partial sequences dropped by the bound
  bool converged = true;         ///< false when an iteration cap stopped the best sequence
  /// Answers that came from the slower exact `visibility` method because an internal
  /// consistency check of the method failed (`global`: a decomposition that could not be built,
  /// a search that lost a path, a path that failed the coverage check). 0 on every input the
  /// tests know; counted so that a user sees it.
  long fallbacks = 0;
  double wall_time_s = 0.0;
};

/// A maximal piece of the path outside the coverage, from where it leaves to where it returns.
struct OutagePiece {
  Vec2 from{0.0, 0.0};
  Vec2 to{0.0, 0.0};
  double length = 0.0;    ///< metres
  double duration = 0.0;  ///< seconds at the UAV's cruise speed
};

/// The outage pieces of a planned path (outage_pieces.hpp) and the limits it was planned for.
struct OutageReport {
  std::vector<OutagePiece> pieces;
  double max_duration = 0.0;    ///< the longest piece's duration, seconds
  double total_duration = 0.0;  ///< all pieces together, seconds
  std::optional<double> max_limit_s;
  std::optional<double> total_limit_s;
};

/// One interface for every method's answer.
struct PlanResult {
  PlanStatus status = PlanStatus::Planned;
  std::string method;
  double length = 0.0;          ///< metres
  double time = 0.0;            ///< seconds at the UAV's cruise speed
  std::vector<int> sequence;    ///< 0-based station indices, in association order
  std::vector<Vec2> waypoints;  ///< start, handover points, goal
  std::vector<Handover> handovers;
  PlanStats stats;
  /// Set by the `outage` method: the path's pieces outside the coverage.
  std::optional<OutageReport> outage;

  [[nodiscard]] bool feasible() const { return status == PlanStatus::Planned; }
};

}  // namespace cellfly::core
