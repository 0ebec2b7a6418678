#pragma once

#include <cstddef>
#include <string>

#include "cellfly/core/planner.hpp"

namespace cellfly::core::outage_dp {

struct OutageDpOptions {
  double grid = 25.0;                   ///< grid step, metres (> 0)
  int neighbours = 16;                  ///< moves from a grid point: 8 (king) or 16 (king and knight)
  std::size_t max_states = 10'000'000;  ///< LimitError beyond this many (vertex, outage level) states
};

/// Counters of the last plan.
struct OutageDpStats {
  std::size_t grid_points = 0;
  std::size_t levels = 0;          ///< outage levels per grid point (run levels times total levels)
  std::size_t states_settled = 0;  ///< states taken from the queue
};

/// The dynamic-programming baseline of Bulut and Guvenc 2018 (the paper's reference [1]): a
/// square grid of step h over the area, moves to the 8 or 16 nearest grid points, the start
/// and the goal joined to the grid points within 2h; the state is a grid point and the outage
/// used so far, discretised in steps of h (the current outage piece when each piece is
/// limited, the total when the total is), and a shortest-path search over the states. Each
/// state keeps the shortest walk reaching it, with that walk's outage measured exactly
/// (segment_outage): a move is taken only when the measured outage meets the limits, so every
/// answer meets them; the discretisation only decides which of two walks to one grid point
/// is kept, so the answer is no shorter than the exact optimum and may miss a feasible path.
class OutageDpPlanner final : public Planner {
 public:
  explicit OutageDpPlanner(OutageDpOptions options = {});
  [[nodiscard]] std::string name() const override { return "outage-dp"; }
  PlanResult plan(const Scenario& scenario) override;
  [[nodiscard]] const OutageDpStats& last_stats() const { return stats_; }

 private:
  OutageDpOptions options_;
  OutageDpStats stats_;
};

}  // namespace cellfly::core::outage_dp
