#include "cellfly/core/global/global_network.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include "cellfly/core/path_result.hpp"
#include "cellfly/geometry/segment_disk.hpp"
#include "interval_search.hpp"

namespace cellfly::core::global {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

std::vector<int> components(const geometry::CoverageDecomposition& dec) {
  std::vector<int> parent(dec.cell_count());
  std::iota(parent.begin(), parent.end(), 0);
  for (const geometry::Portal& p : dec.portals) {
    parent[static_cast<std::size_t>(find_root(parent, p.cell_a))] = find_root(parent, p.cell_b);
  }
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = find_root(parent, static_cast<int>(i));
  return parent;
}

double length_tolerance(const std::vector<Disk>& disks) {
  double rmax = 0.0;
  for (const Disk& d : disks) rmax = std::max(rmax, d.radius);
  return 2.0 * geometry::slack(rmax);
}

}  // namespace

GlobalNetwork::GlobalNetwork(const std::vector<Disk>& disks, UavParams uav)
    : dec_(geometry::decompose_coverage(disks)),
      locator_(dec_),
      component_(components(dec_)),
      uav_(uav),
      tol_(length_tolerance(disks)) {}

GlobalNetwork::GlobalNetwork(const Scenario& scenario) : GlobalNetwork(scenario.disks(), scenario.uav) {}

std::vector<int> GlobalNetwork::cells_at(const Vec2& p) const {
  std::vector<int> cells;
  const int best = locator_.least_power(p);
  if (best < 0) return cells;
  // The least-power cell, and every cell reached through a portal that p lies on.
  cells.push_back(best);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    for (int pi : dec_.portals_of(cells[k])) {
      const geometry::Portal& portal = dec_.portals[static_cast<std::size_t>(pi)];
      if (geometry::point_segment_distance(p, portal.end0, portal.end1) > tol_) continue;
      const int other = portal.other(cells[k]);
      if (std::find(cells.begin(), cells.end(), other) == cells.end()) cells.push_back(other);
    }
  }
  return cells;
}

PlanResult GlobalNetwork::query(const Vec2& start, const Vec2& goal, QueryStats* stats) const {
  const auto t0 = std::chrono::steady_clock::now();
  QueryStats local;
  QueryStats& st = stats ? *stats : local;
  st = {};
  auto finish = [&](PlanResult r) {
    r.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  detail::SearchInput in;
  in.decomposition = &dec_;
  in.start = start;
  in.goal = goal;
  in.tol = tol_;
  in.start_cells = cells_at(start);
  if (in.start_cells.empty()) return finish(infeasible_result(PlanStatus::StartUncovered, "global"));
  in.goal_cells = cells_at(goal);
  if (in.goal_cells.empty()) return finish(infeasible_result(PlanStatus::GoalUncovered, "global"));
  if (component(in.start_cells.front()) != component(in.goal_cells.front())) {
    return finish(infeasible_result(PlanStatus::Disconnected, "global"));
  }

  Scenario speed_only;
  speed_only.uav = uav_;
  PlanResult result;
  result.method = "global";
  for (int c : in.start_cells) {
    if (std::find(in.goal_cells.begin(), in.goal_cells.end(), c) != in.goal_cells.end()) {
      // One convex cell holds both: the straight segment.
      fill_path(result, speed_only, {c}, {start, goal});
      return finish(result);
    }
  }
  const detail::SearchPath path = detail::interval_search(in, st);
  if (!path.found) {
    // Start and goal share a component, so a path exists: losing it is a defect, not a status.
    throw std::logic_error("global: the interval search missed a path between connected cells");
  }
  fill_path(result, speed_only, path.cells, path.points);
  return finish(result);
}

std::size_t GlobalNetwork::memory_bytes() const {
  return dec_.memory_bytes() + locator_.memory_bytes() + component_.capacity() * sizeof(int);
}

}  // namespace cellfly::core::global
