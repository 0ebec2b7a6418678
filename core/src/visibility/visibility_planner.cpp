#include "cellfly/core/visibility/visibility_planner.hpp"

#include <chrono>
#include <limits>
#include <queue>
#include <string>

#include "cellfly/core/path_association.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/union_corners.hpp"

namespace cellfly::core::visibility {

namespace {

using geometry::DiskIndex;
using geometry::UnionCorner;

constexpr std::size_t kStart = 0;
constexpr std::size_t kGoal = 1;
constexpr std::size_t kFirstCorner = 2;

struct Search {
  const DiskIndex& index;
  const std::vector<UnionCorner>& corners;
  std::vector<Vec2> points;  // start, goal, corners
  VisibilityStats& stats;
  VisibilityOptions options;

  // A shortest path bends at a corner only when it arrives and leaves tangent to the
  // obstacle there (geometry::may_bend_arriving); leaving along d is arriving along -d
  // on the reversed path.
  [[nodiscard]] bool edge_may_be_used(std::size_t v, std::size_t w) const {
    if (!options.tangent_pruning) return true;
    const Vec2 d = points[w] - points[v];
    if (v >= kFirstCorner && !geometry::may_bend_arriving(corners[v - kFirstCorner], -d, index)) return false;
    if (w >= kFirstCorner && !geometry::may_bend_arriving(corners[w - kFirstCorner], d, index)) return false;
    return true;
  }

  // Vertex indices of the shortest start-goal path, or empty when the goal is unreachable.
  std::vector<std::size_t> run() {
    const std::size_t n = points.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(n, inf);
    std::vector<std::size_t> prev(n, n);
    std::vector<char> settled(n, 0);
    const Vec2 goal = points[kGoal];
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    dist[kStart] = 0.0;
    auto heuristic = [&](std::size_t v) { return options.goal_heuristic ? (goal - points[v]).norm() : 0.0; };
    open.push({heuristic(kStart), kStart});
    while (!open.empty()) {
      const std::size_t v = open.top().second;
      open.pop();
      if (settled[v]) continue;
      settled[v] = 1;
      ++stats.expansions;
      if (v == kGoal) break;
      for (std::size_t w = 0; w < n; ++w) {
        if (settled[w]) continue;
        const double step = (points[w] - points[v]).norm();
        const double candidate = dist[v] + step;
        if (candidate >= dist[w]) continue;
        const double to_goal = heuristic(w);
        if (candidate + to_goal >= dist[kGoal]) continue;
        if (!edge_may_be_used(v, w)) continue;
        ++stats.segment_tests;
        if (!index.covers_segment(points[v], points[w])) continue;
        dist[w] = candidate;
        prev[w] = v;
        open.push({candidate + to_goal, w});
      }
    }
    if (dist[kGoal] == inf) return {};
    std::vector<std::size_t> path;
    for (std::size_t v = kGoal; v != n; v = prev[v]) path.push_back(v);
    return {path.rbegin(), path.rend()};
  }
};

}  // namespace

PlanResult VisibilityPlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = {};
  const DiskIndex index(scenario.disks());
  PlanResult result;
  if (!index.covers(scenario.start)) {
    result = infeasible_result(PlanStatus::StartUncovered, name());
  } else if (!index.covers(scenario.goal)) {
    result = infeasible_result(PlanStatus::GoalUncovered, name());
  } else {
    const std::vector<UnionCorner> corners = geometry::union_corners(index);
    stats_.corners = corners.size();
    if (corners.size() > options_.max_corners) {
      throw LimitError("visibility: " + std::to_string(corners.size()) + " union corners exceed the limit of " +
                       std::to_string(options_.max_corners) + " (use --method global)");
    }
    Search search{index, corners, {scenario.start, scenario.goal}, stats_, options_};
    search.points.reserve(corners.size() + 2);
    for (const UnionCorner& c : corners) search.points.push_back(c.point);
    const std::vector<std::size_t> path = search.run();
    if (path.empty()) {
      result = infeasible_result(PlanStatus::Disconnected, name());
    } else {
      std::vector<Vec2> polyline;
      for (std::size_t v : path) polyline.push_back(search.points[v]);
      const AssociatedPath assoc = associate_nearest_stations(index, polyline);
      result.method = name();
      fill_path(result, scenario, assoc.sequence, assoc.points);
      result.stats.sequences_evaluated = 1;
    }
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::visibility
