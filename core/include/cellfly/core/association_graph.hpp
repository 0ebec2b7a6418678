#pragma once

#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// The graph G of docs/math.md section 2 "Association sequences" over the stations: an edge when two disks
/// overlap (tangency counts), plus which stations cover the start and the goal.
class AssociationGraph {
 public:
  explicit AssociationGraph(const Scenario& scenario);

  [[nodiscard]] std::size_t size() const { return neighbours_.size(); }
  [[nodiscard]] const std::vector<int>& neighbours(int station) const { return neighbours_[station]; }
  [[nodiscard]] const std::vector<int>& start_stations() const { return start_stations_; }
  [[nodiscard]] const std::vector<int>& goal_stations() const { return goal_stations_; }
  [[nodiscard]] bool covers_goal(int station) const { return covers_goal_[station]; }

  /// Planned when start and goal are connected through the graph, else the reason.
  [[nodiscard]] PlanStatus feasibility() const;
  /// Hop distance of every station from the nearest goal-covering station (-1 unreachable).
  [[nodiscard]] std::vector<int> hops_to_goal() const;

 private:
  std::vector<std::vector<int>> neighbours_;
  std::vector<int> start_stations_;
  std::vector<int> goal_stations_;
  std::vector<char> covers_goal_;
};

}  // namespace cellfly::core
