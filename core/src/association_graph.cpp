#include "cellfly/core/association_graph.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "cellfly/geometry/tolerance.hpp"

namespace cellfly::core {

namespace {

// Uniform grid over the station centres, cell size = twice the largest radius, so every
// overlapping pair sits in the same or a neighbouring cell: O(L) expected instead of O(L^2).
std::vector<std::vector<int>> overlap_lists(const Scenario& sc) {
  const std::size_t n = sc.stations.size();
  std::vector<std::vector<int>> adj(n);
  if (n == 0) return adj;
  double rmax = 0.0;
  for (const Station& s : sc.stations) rmax = std::max(rmax, s.radius);
  // Two disks overlap up to their slack (geometry::disks_overlap), so the reach is a little over
  // 2 rmax; the cell is a hair wider still, so that rounding in v / cell cannot put a pair two
  // cells apart.
  const double cell = std::max(2.0 * (rmax + geometry::slack(rmax)) * (1.0 + 1e-12), 1e-9);
  // Unsigned: the products wrap instead of overflowing (cells reach 5e11 at |x| = 1e9, R = 1e-3).
  auto key = [](long long ix, long long iy) {
    return static_cast<long long>(static_cast<unsigned long long>(ix) * 73856093ULL ^
                                  static_cast<unsigned long long>(iy) * 19349663ULL);
  };
  // Clamped before the conversion, which is undefined beyond the range of long long.
  auto cell_of = [cell](double v) { return static_cast<long long>(std::clamp(std::floor(v / cell), -0x1p62, 0x1p62)); };
  std::unordered_map<long long, std::vector<int>> grid;
  std::vector<std::pair<long long, long long>> cells(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = sc.stations[i].position;
    cells[i] = {cell_of(p.x()), cell_of(p.y())};
    grid[key(cells[i].first, cells[i].second)].push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find(key(cells[i].first + dx, cells[i].second + dy));
        if (it == grid.end()) continue;
        for (int j : it->second) {
          if (j <= static_cast<int>(i)) continue;
          if (cells[j].first != cells[i].first + dx || cells[j].second != cells[i].second + dy)
            continue;  // hash collision with a far cell
          if (geometry::disks_overlap(sc.disk(i), sc.disk(static_cast<std::size_t>(j)))) {
            adj[i].push_back(j);
            adj[static_cast<std::size_t>(j)].push_back(static_cast<int>(i));
          }
        }
      }
    }
  }
  for (auto& list : adj) std::sort(list.begin(), list.end());
  return adj;
}

}  // namespace

AssociationGraph::AssociationGraph(const Scenario& scenario)
    : neighbours_(overlap_lists(scenario)), covers_goal_(scenario.stations.size(), 0) {
  for (std::size_t i = 0; i < scenario.stations.size(); ++i) {
    const Disk d = scenario.disk(i);
    if (d.contains(scenario.start)) start_stations_.push_back(static_cast<int>(i));
    if (d.contains(scenario.goal)) {
      goal_stations_.push_back(static_cast<int>(i));
      covers_goal_[i] = 1;
    }
  }
}

PlanStatus AssociationGraph::feasibility() const {
  if (start_stations_.empty()) return PlanStatus::StartUncovered;
  if (goal_stations_.empty()) return PlanStatus::GoalUncovered;
  const std::vector<int> hops = hops_to_goal();
  for (int s : start_stations_) {
    if (hops[static_cast<std::size_t>(s)] >= 0) return PlanStatus::Planned;
  }
  return PlanStatus::Disconnected;
}

std::vector<int> AssociationGraph::hops_to_goal() const {
  std::vector<int> hops(size(), -1);
  std::deque<int> queue;
  for (int g : goal_stations_) {
    hops[static_cast<std::size_t>(g)] = 0;
    queue.push_back(g);
  }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int w : neighbours_[static_cast<std::size_t>(v)]) {
      if (hops[static_cast<std::size_t>(w)] < 0) {
        hops[static_cast<std::size_t>(w)] = hops[static_cast<std::size_t>(v)] + 1;
        queue.push_back(w);
      }
    }
  }
  return hops;
}

}  // namespace cellfly::core
